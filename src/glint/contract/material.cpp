#include "glint/contract/material.h"

#include "glint/contract/texture.h"
#include "glint/kits/texturing/bump.h"
#include "glint/math/sampling.h"

namespace glint {

std::vector<ParamSpec> Material::base_params() {
  return {
      {"bump", ParamType::Texture, Default::none(), "Height field (a scalar texture) that perturbs the shading normal (Blinn)"},
      {"bump_strength", ParamType::Float, 1.0, "Multiplies the bump height"},
      {"bump_step", ParamType::Float, Default::none(),
       "Distance in scene units over which the bump's slope is differenced (default: half the pixel's footprint)",
       Range::positive()},
      {"bump_frame", ParamType::Transform, Default::none(),
       "POV-Ray's normal patterns: the bump's frame (its pattern space, placed in object space); the slope "
       "is then differenced in 3D there, bump_step in its units, and the normal tilted by bump_strength "
       "times the slope in that frame"},
      {"normal_map", ParamType::Texture, Default::none(),
       "Tangent-space normal map: rgb = (n + 1) / 2 in the frame of dp/du and the normal"},
      {"normal_scale", ParamType::Float, 1.0,
       "Multiplies the normal map's tangent components (glTF's normalTexture.scale)"},
      {"emission", ParamType::Texture, Default::none(),
       "Radiance emitted (linear RGB); the shape becomes an area light"},
      {"emission_strength", ParamType::Float, 1.0, "Multiplies the emission", Range::non_negative()},
      {"emission_two_sided", ParamType::Bool, true,
       "Emit from both faces; false: from the front only, the side the geometric normal points to"},
  };
}

Color Material::emitted(const Hit& hit) const {
  if (!emission_ || (!emission_two_sided_ && !hit.front_face)) return Color(0.0);
  return emission_->evaluate(hit) * emission_strength_;
}

void Material::apply_base_params(const Params& p) {
  if (p.has("emission") && p.get_float("emission_strength") > 0) {
    emission_ = p.get_texture("emission");
    emission_strength_ = p.get_float("emission_strength");
    emission_two_sided_ = p.get_bool("emission_two_sided");
    // A constant black emission emits nothing: no light is made of it.
    if (const auto* c = dynamic_cast<const ConstantTexture*>(emission_.get()); c && is_black(c->color())) emission_.reset();
  }
  if (!p.has("bump") && !p.has("normal_map")) return;
  auto perturbation = std::make_shared<NormalPerturbation>();
  if (p.has("bump")) perturbation->bump = p.get_texture("bump");
  if (p.has("normal_map")) perturbation->normal_map = p.get_texture("normal_map");
  perturbation->normal_scale = p.get_float("normal_scale");
  perturbation->bump_strength = p.get_float("bump_strength");
  if (p.has("bump_step")) perturbation->bump_step = p.get_float("bump_step");
  if (p.has("bump_frame")) {
    if (!p.has("bump")) p.fail("bump_frame", "needs a \"bump\"");
    if (!p.has("bump_step")) p.fail("bump_frame", "needs a \"bump_step\"");
    perturbation->bump_frame = p.get_transform("bump_frame");
  }
  set_normal_perturbation(std::move(perturbation));
}

// The default sampling of the non-delta lobes: cosine-weighted about the facing shading normal.
std::optional<ScatterSample> Material::sample(const Hit& hit, const Vec3& wo, const Vec2& u) const {
  if (!(lobes() & (kLobeDiffuse | kLobeGlossy))) return std::nullopt;
  Vec3 n = hit.ns;
  if (glm::dot(n, wo) < 0) n = -n;
  Vec3 t, b;
  orthonormal_basis(n, t, b);
  const Vec3 local = sample_cosine_hemisphere(u);
  ScatterSample s;
  s.wi = local.x * t + local.y * b + local.z * n;
  s.pdf = cosine_hemisphere_pdf(local.z);
  if (s.pdf <= 0) return std::nullopt;
  s.weight = eval(hit, wo, s.wi) / s.pdf;
  s.lobe = lobes() & (kLobeDiffuse | kLobeGlossy);
  return s;
}

double Material::pdf(const Hit& hit, const Vec3& wo, const Vec3& wi) const {
  Vec3 n = hit.ns;
  if (glm::dot(n, wo) < 0) n = -n;
  return cosine_hemisphere_pdf(glm::dot(n, wi));
}

}  // namespace glint
