// A dielectric: Fresnel-weighted reflection and refraction, total internal reflection, a filter
// tint and Beer-Lambert absorption inside. The POV-Ray twin of the smooth case is
// pigment {rgbf <tint, 1>} finish {reflection {0, 1 fresnel on} conserve_energy} interior {ior n}.
//
// roughness 0 is smooth glass: two delta lobes, traced as specular branches. roughness > 0 is
// rough glass after Walter et al. 2007 ("Microfacet models for refraction through rough
// surfaces"): GGX normals with alpha = roughness^2 and height-correlated Smith masking G2. With
// eta = n_t / n_i on the side of wo, and m the (generalised) half vector normalize(wo + eta wi)
// turned to the outside,
//   reflection    f = F D G2 / (4 |n.wo| |n.wi|)                                     (eq. 20)
//   transmission  f = tint (1 - F) D G2 |wi.m| |wo.m| / (|n.wi| |n.wo| (wi.m + wo.m / eta)^2)
// which is eq. 21 without its 1 / eta^2 radiance scaling, as in the smooth branch (POV-Ray does
// not scale either), so that the rough lobe tends to the smooth one as roughness goes to 0.
// Sampling picks reflection with probability clamp(F(n.wo), 0.1, 0.9) (the Fresnel term of the
// macro-surface, so the choice needs no third random number), draws a normal visible from wo
// (Heitz 2018) and reflects or refracts about it; a refraction that is totally reflected is lost.
#include "glint/contract/plugin.h"
#include "glint/math/microfacet.h"
#include "glint/math/optics.h"

namespace glint {
namespace {

class Glass final : public Material {
 public:
  explicit Glass(const Params& p)
      : ior_(p.get_float("ior")),
        tint_(p.get_texture("tint")),
        absorption_(p.get_color("absorption")),
        roughness_(p.get_float("roughness")),
        ggx_(roughness_ * roughness_) {}

  unsigned lobes() const override {
    return (glossy() ? kLobeGlossy : kLobeSpecular) | kLobeReflection | kLobeTransmission;
  }

  int specular_branches(const Hit& hit, const Vec3& wo, SpecularBranch* out) const override {
    if (glossy()) return 0;
    const Vec3 n = hit.facing_normal();
    const Vec3 d = -wo;
    const double eta = hit.front_face ? 1.0 / ior_ : ior_;  // n_incident / n_transmitted
    const auto refracted = refract(d, n, eta);
    out[0].direction = reflect(d, n);
    out[0].lobe = kLobeSpecular | kLobeReflection;
    if (!refracted) {
      out[0].weight = Color(1.0);
      out[0].total_internal_reflection = true;
      return 1;
    }
    const double f = fresnel_dielectric(glm::dot(wo, n), 1.0 / eta);
    out[0].weight = Color(f);
    out[1].direction = glm::normalize(*refracted);
    out[1].weight = tint_->evaluate(hit) * (1.0 - f);
    out[1].lobe = kLobeSpecular | kLobeTransmission;
    out[1].eta = eta;
    return 2;
  }

  Color eval(const Hit& hit, const Vec3& wo, const Vec3& wi, unsigned lobes) const override {
    if (!glossy() || !(lobes & kLobeGlossy)) return Color(0.0);
    const ShadingFrame f(hit.ns);
    const Vec3 lo = f.to_local(wo), li = f.to_local(wi);
    Vec3 m;
    if (!half_vector(lo, li, m)) return Color(0.0);
    const double fr = fresnel(lo, m);
    const double dg = ggx_.d(m) * ggx_.g2(lo, li);
    if (lo.z * li.z > 0) return Color(fr * dg / (4 * std::abs(lo.z)));
    const double eta = side_eta(lo);
    const double denom = sqr(glm::dot(li, m) + glm::dot(lo, m) / eta);
    return tint_->evaluate(hit) *
           ((1 - fr) * dg * std::abs(glm::dot(li, m) * glm::dot(lo, m)) / (std::abs(lo.z) * denom));
  }

  std::optional<ScatterSample> sample(const Hit& hit, const Vec3& wo, const Vec2& u) const override {
    if (!glossy()) return std::nullopt;
    const ShadingFrame f(hit.ns);
    const Vec3 lo = f.to_local(wo);
    if (lo.z == 0) return std::nullopt;
    const double pr = reflect_probability(lo);
    const bool reflection = u.x < pr;
    const Vec2 um(reflection ? u.x / pr : (u.x - pr) / (1 - pr), u.y);
    const Vec3 m = ggx_.sample_visible(lo, um);
    Vec3 li;
    if (reflection) {
      li = 2 * glm::dot(lo, m) * m - lo;
      if (li.z * lo.z <= 0) return std::nullopt;
    } else {
      const Vec3 n = lo.z > 0 ? m : -m;  // the microfacet normal facing wo
      const auto refracted = refract(-lo, n, 1.0 / side_eta(lo));
      if (!refracted) return std::nullopt;
      li = glm::normalize(*refracted);
      if (li.z * lo.z >= 0) return std::nullopt;
    }
    ScatterSample s;
    s.wi = f.to_world(li);
    s.pdf = local_pdf(lo, li);
    if (!(s.pdf > 0)) return std::nullopt;
    s.weight = eval(hit, wo, s.wi, kLobeAll) / s.pdf;
    s.lobe = kLobeGlossy | (reflection ? kLobeReflection : kLobeTransmission);
    return s;
  }

  double pdf(const Hit& hit, const Vec3& wo, const Vec3& wi) const override {
    if (!glossy()) return 0.0;
    const ShadingFrame f(hit.ns);
    return local_pdf(f.to_local(wo), f.to_local(wi));
  }

  Color shadow_filter(const Hit& hit) const override { return tint_->evaluate(hit); }
  bool has_interior_absorption() const override { return max_component(absorption_) > 0; }
  Color interior_transmittance(double distance) const override { return glm::exp(-absorption_ * distance); }
  Color albedo(const Hit& hit) const override { return tint_->evaluate(hit); }

 private:
  // The shading frame, +z along the outward shading normal (wo may be on either side).
  bool glossy() const { return roughness_ > 0; }
  // n_t / n_i for light crossing the surface from the side of wo.
  double side_eta(const Vec3& lo) const { return lo.z > 0 ? ior_ : 1.0 / ior_; }
  double fresnel(const Vec3& lo, const Vec3& m) const { return fresnel_dielectric(glm::dot(lo, m), side_eta(lo)); }
  double reflect_probability(const Vec3& lo) const {
    return std::clamp(fresnel_dielectric(lo.z, side_eta(lo)), 0.1, 0.9);
  }

  // The microfacet normal (outside, m.z > 0) that takes wo to wi by reflection or refraction;
  // false where there is none or it would face away from either direction.
  bool half_vector(const Vec3& lo, const Vec3& li, Vec3& m) const {
    if (lo.z == 0 || li.z == 0) return false;
    const double eta = lo.z * li.z > 0 ? 1.0 : side_eta(lo);
    m = li * eta + lo;
    if (glm::dot(m, m) == 0) return false;
    m = glm::normalize(m);
    if (m.z < 0) m = -m;
    return glm::dot(m, li) * li.z > 0 && glm::dot(m, lo) * lo.z > 0;
  }

  // The density of sample(): the choice of lobe times the visible-normal density carried to wi
  // by the reflection (1 / (4 |wo.m|)) or refraction (|wi.m| / (wi.m + wo.m / eta)^2) Jacobian.
  double local_pdf(const Vec3& lo, const Vec3& li) const {
    Vec3 m;
    if (!half_vector(lo, li, m)) return 0.0;
    const double pr = reflect_probability(lo);
    const double pm = ggx_.visible_pdf(lo, m);
    if (lo.z * li.z > 0) return pr * pm / (4 * std::abs(glm::dot(lo, m)));
    const double denom = sqr(glm::dot(li, m) + glm::dot(lo, m) / side_eta(lo));
    return (1 - pr) * pm * std::abs(glm::dot(li, m)) / denom;
  }

  double ior_;
  std::shared_ptr<const Texture> tint_;
  Color absorption_;
  double roughness_;
  GgxDistribution ggx_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Material>(
      Schema{"material", "glass", "A dielectric, smooth or rough, with Fresnel reflection, refraction and absorption.",
             {
                 {"ior", ParamType::Float, 1.5, "Index of refraction (outside is 1)", Range::positive()},
                 {"tint", ParamType::Texture, 1.0, "Filter colour of transmitted light", Range::closed(0, 1)},
                 {"absorption", ParamType::Color, 0.0, "Absorption coefficient per unit length inside",
                  Range::non_negative()},
                 {"roughness", ParamType::Float, 0.0,
                  "0: smooth glass; above, a rough GGX interface with alpha = roughness^2", Range::closed(0, 1)},
             }},
      [](const Params& p) { return std::make_unique<Glass>(p); });
}
