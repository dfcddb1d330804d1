// A perfect mirror: one delta reflection lobe, tinted, optionally weighted by the Fresnel
// reflectance of a dielectric of the given index (POV-Ray's `reflection {0, tint fresnel on}`).
#include "glint/optics.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class Mirror final : public SpecularMaterial {
 public:
  explicit Mirror(const Params& p)
      : tint_(p.get_texture("tint")), fresnel_(p.get_bool("fresnel")), ior_(p.get_float("ior")) {}

  unsigned lobes() const override { return kLobeSpecular | kLobeReflection; }

  int specular_branches(const Hit& hit, const Vec3& wo, SpecularBranch* out) const override {
    const Vec3 n = hit.facing_normal();
    out[0].direction = reflect(-wo, n);
    out[0].weight = tint_->evaluate(hit);
    if (fresnel_) out[0].weight *= fresnel_dielectric(glm::dot(wo, n), ior_);
    out[0].lobe = kLobeSpecular | kLobeReflection;
    return 1;
  }
  Color albedo(const Hit& hit) const override { return tint_->evaluate(hit); }

 private:
  std::shared_ptr<const Texture> tint_;
  bool fresnel_;
  double ior_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Material>(
      Schema{"material", "mirror", "A perfect mirror with an optional tint and Fresnel falloff.",
             {
                 {"tint", ParamType::Texture, 1.0, "Reflected colour (a mirror reflects at most what arrives)",
                  Range::closed(0, 1)},
                 {"fresnel", ParamType::Bool, false, "Weight reflection by the dielectric Fresnel reflectance"},
                 {"ior", ParamType::Float, 1.5, "Index of refraction for the Fresnel term", Range::positive()},
             }},
      [](const Params& p) { return std::make_unique<Mirror>(p); });
}
