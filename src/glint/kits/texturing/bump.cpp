#include "glint/kits/texturing/bump.h"

#include "glint/contract/material.h"
#include "glint/contract/shape.h"
#include "glint/kits/texturing/filtered_pattern.h"

namespace glint {
namespace {

// The height at the hit moved by (du, dv) in uv: its point, object point and uv move together, so
// both uv textures and solid textures see the step.
double height_at(const Hit& hit, const Texture& height, double du, double dv) {
  Hit moved = hit;
  moved.uv += Vec2(du, dv);
  moved.p += du * hit.dpdu + dv * hit.dpdv;
  moved.p_object += du * hit.dpdu_object + dv * hit.dpdv_object;
  return height.evaluate(moved).x;
}

// The finite-difference step in one parameter: half the footprint, as pbrt-v4's BumpMap takes it,
// or a small fixed step when the ray carries no differentials.
double bump_step(double dx, double dy) {
  const double d = footprint_half_width(dx, dy);
  return d > 0 ? d : 5e-4;
}

}  // namespace

Vec3 bump_normal(const Hit& hit, const Texture& height, double strength, double step) {
  double du = bump_step(hit.dudx, hit.dudy), dv = bump_step(hit.dvdx, hit.dvdy);
  if (step > 0) {
    const double lu = glm::length(hit.dpdu), lv = glm::length(hit.dpdv);
    if (lu > 0) du = step / lu;
    if (lv > 0) dv = step / lv;
  }
  const double h = height.evaluate(hit).x;
  const double hu = (height_at(hit, height, du, 0) - height_at(hit, height, -du, 0)) / (2 * du);
  const double hv = (height_at(hit, height, 0, dv) - height_at(hit, height, 0, -dv)) / (2 * dv);
  const Vec3& n = hit.ns;
  const Vec3 dpdu = hit.dpdu + strength * (hu * n + h * hit.dndu);
  const Vec3 dpdv = hit.dpdv + strength * (hv * n + h * hit.dndv);
  Vec3 bumped = glm::cross(dpdu, dpdv);
  if (glm::dot(glm::cross(hit.dpdu, hit.dpdv), n) < 0) bumped = -bumped;  // the (u, v) frame's handedness
  const double length = glm::length(bumped);
  return length > 0 && std::isfinite(length) ? bumped / length : n;
}

Vec3 pattern_frame_bump_normal(const Hit& hit, const Texture& height, double strength, double step,
                               const Transform& frame) {
  // The pattern's frame in the world: through the shape's own transform where it has one (a
  // triangle mesh gives textures the world point itself).
  const auto* analytic = dynamic_cast<const AnalyticShape*>(hit.shape);
  const Transform to_world = analytic ? analytic->to_world(hit.time) * frame : frame;
  const Vec3 facing = hit.facing_normal();
  const Vec3 n_pattern = glm::transpose(Mat3(to_world.matrix())) * facing;
  if (!(glm::dot(n_pattern, n_pattern) > 0)) return hit.ns;
  // The height at the tetrahedron's corners; sum_i h_i e_i is (4/3) step times the gradient.
  static const Vec3 corners[4] = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  Vec3 sum(0.0);
  for (const Vec3& c : corners) {
    const Vec3 offset = c * (step / std::sqrt(3.0));
    Hit moved = hit;
    moved.p += to_world.vector(offset);
    moved.p_object += frame.vector(offset);
    sum += height.evaluate(moved).x * (c / std::sqrt(3.0));
  }
  const Vec3 tilted = glm::normalize(n_pattern) - strength * (3 / (4 * step)) * sum;
  const Vec3 n = to_world.normal(tilted);
  const double length = glm::length(n);
  if (!(length > 0) || !std::isfinite(length)) return hit.ns;
  return (hit.front_face ? 1.0 : -1.0) * n / length;  // back on the shading normal's side
}

Vec3 normal_map_normal(const Hit& hit, const Texture& map, double scale) {
  const Vec3& n = hit.ns;
  Vec3 t = hit.dpdu - glm::dot(hit.dpdu, n) * n, b;
  if (glm::dot(t, t) > 0) {
    t = glm::normalize(t);
    b = glm::cross(n, t);
    if (glm::dot(b, hit.dpdv) < 0) b = -b;  // the bitangent follows v
  } else {
    orthonormal_basis(n, t, b);
  }
  const Vec3 c = 2.0 * map.evaluate(hit) - 1.0;
  const Vec3 mapped = scale * (c.x * t + c.y * b) + c.z * n;
  const double length = glm::length(mapped);
  return length > 0 && std::isfinite(length) ? mapped / length : n;
}

Vec3 keep_facing_viewer(const Vec3& n, const Vec3& ng, const Vec3& wo) {
  constexpr double kMargin = 1e-3;
  const double side = glm::dot(ng, wo) >= 0 ? 1.0 : -1.0;
  const Vec3 g = side * ng;
  Vec3 f = side * n;
  if (const double c = glm::dot(f, wo); c < kMargin) f = glm::normalize(f + (kMargin - c) * wo);
  // wo is on g's side, so moving toward g cannot undo the step above.
  if (const double c = glm::dot(f, g); c < kMargin) f = glm::normalize(f + (kMargin - c) * g);
  return side * f;
}

void perturb_shading_normal(Hit& hit) {
  const NormalPerturbation* perturbation = hit.material ? hit.material->normal_perturbation() : nullptr;
  if (!perturbation) return;
  if (perturbation->normal_map) hit.ns = normal_map_normal(hit, *perturbation->normal_map, perturbation->normal_scale);
  if (perturbation->bump && perturbation->bump_frame)
    hit.ns = pattern_frame_bump_normal(hit, *perturbation->bump, perturbation->bump_strength, perturbation->bump_step,
                                       *perturbation->bump_frame);
  else if (perturbation->bump)
    hit.ns = bump_normal(hit, *perturbation->bump, perturbation->bump_strength, perturbation->bump_step);
  hit.ns = keep_facing_viewer(hit.ns, hit.ng, hit.wo);
}

}  // namespace glint
