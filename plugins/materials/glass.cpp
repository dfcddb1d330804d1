// A dielectric: Fresnel-weighted mirror reflection and Snell refraction, total internal reflection,
// a filter tint and Beer-Lambert absorption inside. The POV-Ray twin is
// pigment {rgbf <tint, 1>} finish {reflection {0, 1 fresnel on} conserve_energy} interior {ior n}.
#include "glint/optics.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class Glass final : public SpecularMaterial {
 public:
  explicit Glass(const Params& p)
      : ior_(p.get_float("ior")), tint_(p.get_texture("tint")), absorption_(p.get_color("absorption")) {}

  unsigned lobes() const override { return kLobeSpecular | kLobeReflection | kLobeTransmission; }

  int specular_branches(const Hit& hit, const Vec3& wo, SpecularBranch* out) const override {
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

  Color shadow_filter(const Hit& hit) const override { return tint_->evaluate(hit); }
  bool has_interior_absorption() const override { return max_component(absorption_) > 0; }
  Color interior_transmittance(double distance) const override { return glm::exp(-absorption_ * distance); }
  Color albedo(const Hit& hit) const override { return tint_->evaluate(hit); }

 private:
  double ior_;
  std::shared_ptr<const Texture> tint_;
  Color absorption_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Material>(
      Schema{"material", "glass", "A dielectric with Fresnel reflection, refraction and absorption.",
             {
                 {"ior", ParamType::Float, 1.5, "Index of refraction (outside is 1)", Range::positive()},
                 {"tint", ParamType::Texture, 1.0, "Filter colour of transmitted light", Range::closed(0, 1)},
                 {"absorption", ParamType::Color, 0.0, "Absorption coefficient per unit length inside",
                  Range::non_negative()},
             }},
      [](const Params& p) { return std::make_unique<Glass>(p); });
}
