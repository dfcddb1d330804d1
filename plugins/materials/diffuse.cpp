// A Lambertian reflector, f = reflectance / pi, sampled by the cosine (the material's default).
// Unlike phong it has no ambient term: indirect light is the integrator's business.
#include "glint/contract/plugin.h"

namespace glint {
namespace {

class Diffuse final : public Material {
 public:
  explicit Diffuse(const Params& p) : reflectance_(p.get_texture("reflectance")) {}

  unsigned lobes() const override { return kLobeDiffuse | kLobeReflection; }

  Color eval(const Hit& hit, const Vec3& wo, const Vec3& wi, unsigned lobes) const override {
    if (!(lobes & kLobeDiffuse)) return Color(0.0);
    const Vec3 n = glm::dot(hit.ns, wo) < 0 ? -hit.ns : hit.ns;  // as the default sampling turns it
    const double cos_i = glm::dot(n, wi);
    if (cos_i <= 0) return Color(0.0);
    return reflectance_->evaluate(hit) * (cos_i / kPi);
  }

  Color albedo(const Hit& hit) const override { return reflectance_->evaluate(hit); }

 private:
  std::shared_ptr<const Texture> reflectance_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Material>(Schema{"material", "diffuse", "A Lambertian reflector.",
                                {
                                    {"reflectance", ParamType::Texture, Default::vec(0.8, 0.8, 0.8),
                                     "Fraction of the light reflected, per channel", Range::closed(0, 1)},
                                }},
                         [](const Params& p) { return std::make_unique<Diffuse>(p); });
}
