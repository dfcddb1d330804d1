// Shading-normal perturbation shared by every material: Blinn's bump mapping (1978) from a scalar
// height texture, and tangent-space normal maps. Neither may turn the shading normal away from the
// viewer: the result is bent back toward the viewer and the geometric side (as pbrt and Cycles do).
#pragma once

#include "glint/contract/ray.h"
#include "glint/contract/texture.h"
#include "glint/math/transform.h"

#include <memory>
#include <optional>

namespace glint {

struct NormalPerturbation {
  std::shared_ptr<const Texture> bump;  // height along the normal (channel 0), in scene units
  double bump_strength = 1;             // multiplies the height
  double bump_step = 0;                 // difference step in scene units; 0: half the pixel footprint
  // POV-Ray's normal patterns: the frame (pattern space to object space) in which the slope is
  // differenced in 3D and the normal tilted; bump_step is then in that frame's units.
  std::optional<Transform> bump_frame;
  std::shared_ptr<const Texture> normal_map;  // tangent-space normal, rgb = (n + 1) / 2
  double normal_scale = 1;                    // multiplies the map's tangent components
};

// The shading normal of the displaced surface p + s h(u, v) n (Blinn): with h_u, h_v central
// differences of h over a step the size of the pixel's footprint in uv (or a small fixed step
// without differentials; or `step` scene units when given), dp'/du = dp/du + s h_u n + s h dn/du,
// likewise v, and
// n' = dp'/du x dp'/dv on the side of n. Object-space textures see the step through
// dpdu_object/dpdv_object.
Vec3 bump_normal(const Hit& hit, const Texture& height, double strength, double step = 0);
// POV-Ray's perturbation by a normal pattern (docs/povray_model.md section 6): the normal, turned
// to face the viewer, moved into the pattern's frame and normalised there, tilted by -strength
// times the height's gradient in that frame, differenced in 3D at the four corners of a
// tetrahedron `step` from the point, and moved back. Unlike Blinn's bump, the gradient's part
// along the normal counts, and a pattern that changes only across the surface tilts it too.
Vec3 pattern_frame_bump_normal(const Hit& hit, const Texture& height, double strength, double step,
                               const Transform& frame);
// The normal a tangent-space normal map gives: the tangent from dp/du made orthogonal to the
// shading normal, the bitangent completing a frame of the surface's handedness; scale multiplies
// the tangent components (glTF's normalTexture.scale).
Vec3 normal_map_normal(const Hit& hit, const Texture& map, double scale = 1);
// n (on ng's side, unit) bent so that, turned to face wo, it faces the viewer and stays on the
// geometric side the viewer is on, each by at least a small margin.
Vec3 keep_facing_viewer(const Vec3& n, const Vec3& ng, const Vec3& wo);

// Applies the material's perturbation to hit.ns, if it has one.
void perturb_shading_normal(Hit& hit);

}  // namespace glint
