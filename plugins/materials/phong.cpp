// POV-Ray's classic finish: ambient, diffuse with brilliance, Phong and Blinn ("specular")
// highlights, and mirror reflection, with POV-Ray's parameter names and defaults
// (docs/povray_model.md section 3). eval() returns POV-Ray's terms divided by pi, since a light's
// irradiance is pi times its colour: a white surface with diffuse 1 facing a light of colour c
// has radiance c, as in POV-Ray.
#include "glint/contract/plugin.h"
#include "glint/math/optics.h"

namespace glint {
namespace {

class Phong final : public Material {
 public:
  explicit Phong(const Params& p)
      : color_(p.get_texture("color")),
        ambient_(p.get_color("ambient")),
        diffuse_(p.get_float("diffuse")),
        brilliance_(p.get_float("brilliance")),
        phong_(p.get_float("phong")),
        phong_size_(p.get_float("phong_size")),
        specular_(p.get_float("specular")),
        roughness_(p.get_float("roughness")),
        reflection_(p.get_color("reflection")) {}

  unsigned lobes() const override {
    unsigned l = kLobeDiffuse | kLobeReflection;
    if (phong_ > 0 || specular_ > 0) l |= kLobeGlossy;
    if (max_component(reflection_) > 0) l |= kLobeSpecular;
    return l;
  }

  Color eval(const Hit& hit, const Vec3& wo, const Vec3& wi, unsigned lobes) const override {
    const Vec3 n = glm::dot(hit.ns, wo) < 0 ? -hit.ns : hit.ns;
    const double cos_i = glm::dot(n, wi);
    if (cos_i < 1e-10) return Color(0.0);
    const Color c = color_->evaluate(hit);
    Color result = c * diffuse_ * (brilliance_ == 1 ? cos_i : std::pow(cos_i, brilliance_));
    if (!(lobes & kLobeGlossy)) return result / kPi;
    if (phong_ > 0) {
      const double cr = glm::dot(reflect(-wo, n), wi);
      if (cr > 0 && !(phong_size_ >= 60 && cr <= 0.0008)) result += Color(phong_ * std::pow(cr, phong_size_));
    }
    if (specular_ > 0) {
      const Vec3 h = wi + wo;
      const double len = glm::length(h);
      const double ch = len > 0 ? glm::dot(h, n) / len : 0;
      if (ch > 0) result += Color(specular_ * std::pow(ch, 1.0 / roughness_));
    }
    return result / kPi;
  }

  int specular_branches(const Hit& hit, const Vec3& wo, SpecularBranch* out) const override {
    if (max_component(reflection_) <= 0) return 0;
    const Vec3 n = glm::dot(hit.ns, wo) < 0 ? -hit.ns : hit.ns;
    out[0].direction = reflect(-wo, n);
    out[0].weight = reflection_;
    out[0].lobe = kLobeSpecular | kLobeReflection;
    return 1;
  }

  Color ambient(const Hit& hit) const override { return color_->evaluate(hit) * ambient_; }
  Color albedo(const Hit& hit) const override { return color_->evaluate(hit); }

 private:
  std::shared_ptr<const Texture> color_;
  Color ambient_;
  double diffuse_, brilliance_, phong_, phong_size_, specular_, roughness_;
  Color reflection_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Material>(
      Schema{"material", "phong", "POV-Ray's classic finish (ambient, diffuse, phong, specular, reflection).",
             {
                 {"color", ParamType::Texture, Default::vec(0.8, 0.8, 0.8), "Surface colour (POV-Ray pigment)",
                  Range::non_negative()},
                 {"ambient", ParamType::Color, 0.1, "Ambient coefficient, times the scene's ambient_light",
                  Range::non_negative()},
                 {"diffuse", ParamType::Float, 0.6, "Diffuse coefficient", Range::non_negative()},
                 {"brilliance", ParamType::Float, 1.0, "Exponent on the diffuse cosine", Range::non_negative()},
                 {"phong", ParamType::Float, 0.0, "Phong highlight strength", Range::non_negative()},
                 {"phong_size", ParamType::Float, 40.0, "Phong exponent", Range::non_negative()},
                 {"specular", ParamType::Float, 0.0, "Blinn highlight strength", Range::non_negative()},
                 {"roughness", ParamType::Float, 0.05, "Blinn roughness (exponent 1/roughness)", Range::positive()},
                 {"reflection", ParamType::Color, 0.0, "Mirror reflection colour", Range::closed(0, 1)},
             }},
      [](const Params& p) { return std::make_unique<Phong>(p); });
}
