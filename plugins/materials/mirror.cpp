// A mirror, tinted, optionally weighted by the Fresnel reflectance of a dielectric of the given
// index (POV-Ray's `reflection {0, tint fresnel on}`).
//
// roughness 0 is a perfect mirror: one delta lobe, traced as a specular branch. roughness > 0 is a
// glossy microfacet reflector (Cook and Torrance 1982; Walter et al. 2007, "Microfacet models for
// refraction through rough surfaces"): GGX normals with alpha = roughness^2, height-correlated
// Smith masking (Heitz 2014), and
//   f(wo, wi) = tint * F(wo.m) * D(m) * G2(wo, wi) / (4 |n.wo| |n.wi|),  m = normalize(wo + wi),
// with F = 1 unless fresnel. Directions are sampled from the normals visible from wo (Heitz 2018)
// and reflected: pdf(wi) = D_wo(m) / (4 wo.m), so a sample's weight is tint * F * G2 / G1(wo).
// Masking loses the energy of paths that would scatter more than once between microfacets, so
// the lobe reflects a little less than tint at high roughness.
#include "glint/contract/plugin.h"
#include "glint/math/microfacet.h"
#include "glint/math/optics.h"

namespace glint {
namespace {

class Mirror final : public Material {
 public:
  explicit Mirror(const Params& p)
      : tint_(p.get_texture("tint")),
        fresnel_(p.get_bool("fresnel")),
        ior_(p.get_float("ior")),
        roughness_(p.get_float("roughness")),
        ggx_(roughness_ * roughness_) {}

  unsigned lobes() const override { return (glossy() ? kLobeGlossy : kLobeSpecular) | kLobeReflection; }

  int specular_branches(const Hit& hit, const Vec3& wo, SpecularBranch* out) const override {
    if (glossy()) return 0;
    const Vec3 n = hit.facing_normal();
    out[0].direction = reflect(-wo, n);
    out[0].weight = tint_->evaluate(hit);
    if (fresnel_) out[0].weight *= fresnel_dielectric(glm::dot(wo, n), ior_);
    out[0].lobe = kLobeSpecular | kLobeReflection;
    return 1;
  }

  Color eval(const Hit& hit, const Vec3& wo, const Vec3& wi, unsigned lobes) const override {
    if (!glossy() || !(lobes & kLobeGlossy)) return Color(0.0);
    const ShadingFrame f(hit.facing_normal());  // +z on the side the ray arrived from
    const Vec3 lo = f.to_local(wo), li = f.to_local(wi);
    if (lo.z <= 0 || li.z <= 0) return Color(0.0);
    const Vec3 m = glm::normalize(lo + li);
    return tint_->evaluate(hit) * (fresnel(lo, m) * ggx_.d(m) * ggx_.g2(lo, li) / (4 * lo.z));
  }

  std::optional<ScatterSample> sample(const Hit& hit, const Vec3& wo, const Vec2& u) const override {
    if (!glossy()) return std::nullopt;
    const ShadingFrame f(hit.facing_normal());
    const Vec3 lo = f.to_local(wo);
    if (lo.z <= 0) return std::nullopt;
    const Vec3 m = ggx_.sample_visible(lo, u);
    const double lo_m = glm::dot(lo, m);
    const Vec3 li = 2 * lo_m * m - lo;
    if (li.z <= 0 || lo_m <= 0) return std::nullopt;
    ScatterSample s;
    s.wi = f.to_world(li);
    s.pdf = ggx_.visible_pdf(lo, m) / (4 * lo_m);
    if (!(s.pdf > 0)) return std::nullopt;
    s.weight = tint_->evaluate(hit) * (fresnel(lo, m) * ggx_.g2(lo, li) / ggx_.g1(lo));
    s.lobe = kLobeGlossy | kLobeReflection;
    return s;
  }

  double pdf(const Hit& hit, const Vec3& wo, const Vec3& wi) const override {
    if (!glossy()) return 0.0;
    const ShadingFrame f(hit.facing_normal());
    const Vec3 lo = f.to_local(wo), li = f.to_local(wi);
    if (lo.z <= 0 || li.z <= 0) return 0.0;
    const Vec3 m = glm::normalize(lo + li);
    return ggx_.visible_pdf(lo, m) / (4 * glm::dot(lo, m));
  }

  Color albedo(const Hit& hit) const override { return tint_->evaluate(hit); }

 private:
  bool glossy() const { return roughness_ > 0; }
  double fresnel(const Vec3& lo, const Vec3& m) const {
    return fresnel_ ? fresnel_dielectric(glm::dot(lo, m), ior_) : 1.0;
  }

  std::shared_ptr<const Texture> tint_;
  bool fresnel_;
  double ior_, roughness_;
  GgxDistribution ggx_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Material>(
      Schema{"material", "mirror", "A mirror, perfect or glossy, with an optional tint and Fresnel falloff.",
             {
                 {"tint", ParamType::Texture, 1.0, "Reflected colour (a mirror reflects at most what arrives)",
                  Range::closed(0, 1)},
                 {"fresnel", ParamType::Bool, false, "Weight reflection by the dielectric Fresnel reflectance"},
                 {"ior", ParamType::Float, 1.5, "Index of refraction for the Fresnel term", Range::positive()},
                 {"roughness", ParamType::Float, 0.0,
                  "0: a perfect mirror; above, a glossy GGX lobe with alpha = roughness^2", Range::closed(0, 1)},
             }},
      [](const Params& p) { return std::make_unique<Mirror>(p); });
}
