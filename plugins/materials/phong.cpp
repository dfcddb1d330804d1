// POV-Ray's classic finish: ambient, diffuse with brilliance, Phong and Blinn ("specular")
// highlights, and mirror reflection, with POV-Ray's parameter names and defaults
// (docs/povray_model.md section 3). eval() returns POV-Ray's terms divided by pi, since a light's
// irradiance is pi times its colour: a white surface with diffuse 1 facing a light of colour c
// has radiance c, as in POV-Ray.
//
// A partly clear pigment lets `transmit` (POV-Ray's C·filter + transmit) through unbent, and its
// ambient and diffuse terms are scaled by `opacity` (1 − filter − transmit); highlights are not.
// With an `ior` other than 1 that light bends as it passes (a clear pigment on a refracting
// object: POV-Ray's interior ior), and where it cannot leave it is totally reflected, at full
// weight in place of the surface's own reflection (section 4).
// A layered texture is a chain of these: the layer `under` this one shows through `transmit`
// (its light terms and what passes it), while the reflections of all layers add up unscaled, as
// POV-Ray renders them (section 3, "Layered textures").
#include "glint/contract/plugin.h"
#include "glint/math/optics.h"
#include "glint/math/sampling.h"

namespace glint {
namespace {

bool is_zero(const Texture& t) {
  const auto* c = dynamic_cast<const ConstantTexture*>(&t);
  return c && max_component(c->color()) == 0;
}

class Phong final : public Material {
 public:
  explicit Phong(const Params& p)
      : color_(p.get_texture("color")),
        transmit_(p.get_texture("transmit")),
        opacity_(p.get_texture("opacity")),
        under_(p.has("under") ? p.get_material("under") : nullptr),
        ambient_(p.get_color("ambient")),
        diffuse_(p.get_float("diffuse")),
        brilliance_(p.get_float("brilliance")),
        phong_(p.get_float("phong")),
        phong_size_(p.get_float("phong_size")),
        specular_(p.get_float("specular")),
        roughness_(p.get_float("roughness")),
        reflection_(p.get_color("reflection")),
        metallic_(p.get_float("metallic")),
        reflection_metallic_(p.get_float("reflection_metallic")),
        crand_(p.get_float("crand")),
        ior_(p.get_float("ior")),
        clear_(!is_zero(*transmit_)) {
    if (under_ && !clear_) p.fail("under", "cannot show through a layer whose transmit is 0");
    if (under_ && ior_ != 1) p.fail("ior", "cannot bend the light a layer beneath receives");
  }

  unsigned lobes() const override {
    unsigned l = kLobeDiffuse | kLobeReflection;
    if (phong_ > 0 || specular_ > 0) l |= kLobeGlossy;
    if (max_component(reflection_) > 0) l |= kLobeSpecular;
    if (clear_ && (!under_ || under_->lobes() & kLobeTransmission)) l |= kLobeSpecular | kLobeTransmission;
    if (under_) l |= under_->lobes() & ~kLobeTransmission;
    return l;
  }

  Color eval(const Hit& hit, const Vec3& wo, const Vec3& wi, unsigned lobes) const override {
    Color result = own_eval(hit, wo, wi, lobes);
    if (under_) result += transmit_->evaluate(hit) * under_->eval(hit, wo, wi, lobes);
    return result;
  }

  int specular_branches(const Hit& hit, const Vec3& wo, SpecularBranch* out) const override {
    Color reflected = reflection_, through = clear_ ? transmit_->evaluate(hit) : Color(0.0);
    if (reflection_metallic_ > 0 && max_component(reflection_) > 0) {
      const Vec3 n = glm::dot(hit.ns, wo) < 0 ? -hit.ns : hit.ns;
      reflected *= metallic_tint(reflection_metallic_, color_->evaluate(hit), glm::dot(n, wo));
    }
    if (under_) {
      // The layers share the hit's shading normal, so their mirror directions are one.
      SpecularBranch below[2];
      Color passes(0.0);
      for (int i = 0, n = under_->specular_branches(hit, wo, below); i < n; ++i) {
        if (below[i].lobe & kLobeTransmission) passes += below[i].weight;
        else reflected += below[i].weight;
      }
      through *= passes;
    }
    int n = 0;
    if (max_component(reflected) > 0) {
      const Vec3 facing = glm::dot(hit.ns, wo) < 0 ? -hit.ns : hit.ns;
      out[n].direction = reflect(-wo, facing);
      out[n].weight = reflected;
      out[n].lobe = kLobeSpecular | kLobeReflection;
      ++n;
    }
    if (max_component(through) > 0) {
      out[n].direction = -wo;
      out[n].weight = through;
      out[n].lobe = kLobeSpecular | kLobeTransmission;
      if (ior_ != 1) {
        const Vec3 facing = hit.facing_normal();
        const double eta = hit.front_face ? 1.0 / ior_ : ior_;  // n_incident / n_transmitted
        const auto refracted = refract(-wo, facing, eta);
        if (!refracted) {
          out[0].direction = reflect(-wo, facing);
          out[0].weight = Color(1.0);
          out[0].lobe = kLobeSpecular | kLobeReflection;
          out[0].total_internal_reflection = true;
          return 1;
        }
        out[n].direction = glm::normalize(*refracted);
        out[n].eta = eta;
      }
      ++n;
    }
    return n;
  }

  Color ambient(const Hit& hit) const override {
    Color a = color_->evaluate(hit) * ambient_ * opacity_->evaluate(hit).x;
    if (under_) a += transmit_->evaluate(hit) * under_->ambient(hit);
    return a;
  }
  Color shadow_filter(const Hit& hit) const override {
    if (!clear_) return Color(0.0);
    const Color t = transmit_->evaluate(hit);
    return under_ ? t * under_->shadow_filter(hit) : t;
  }
  Color albedo(const Hit& hit) const override { return color_->evaluate(hit); }

 private:
  Color own_eval(const Hit& hit, const Vec3& wo, const Vec3& wi, unsigned lobes) const {
    const Vec3 n = glm::dot(hit.ns, wo) < 0 ? -hit.ns : hit.ns;
    const double cos_i = glm::dot(n, wi);
    if (cos_i < 1e-10) return Color(0.0);
    const Color c = color_->evaluate(hit);
    const double opacity = clear_ ? opacity_->evaluate(hit).x : 1.0;
    double diffuse = diffuse_ * opacity;
    if (crand_ > 0) diffuse *= 1 - crand_ * (mix_bits(hash_point(hit.p)) >> 11) * 0x1p-53;
    Color result = c * diffuse * (brilliance_ == 1 ? cos_i : std::pow(cos_i, brilliance_));
    if (!(lobes & kLobeGlossy)) return result / kPi;
    double highlight = 0;
    if (phong_ > 0) {
      const double cr = glm::dot(reflect(-wo, n), wi);
      if (cr > 0 && !(phong_size_ >= 60 && cr <= 0.0008)) highlight += phong_ * std::pow(cr, phong_size_);
    }
    if (specular_ > 0) {
      const Vec3 h = wi + wo;
      const double len = glm::length(h);
      const double ch = len > 0 ? glm::dot(h, n) / len : 0;
      if (ch > 0) highlight += specular_ * std::pow(ch, 1.0 / roughness_);
    }
    if (highlight > 0) result += highlight * (metallic_ > 0 ? metallic_tint(metallic_, c, cos_i) : Color(1.0));
    return result / kPi;
  }

  // POV-Ray's metallic: 1 + m (1 - F) (C - 1), F an approximate Fresnel curve of the angle
  // (docs/povray_model.md section 3), so highlights and reflections take the surface's colour
  // away from grazing.
  static Color metallic_tint(double m, const Color& c, double cosine) {
    const double x = std::acos(std::clamp(cosine, -1.0, 1.0)) / (kPi / 2);
    const double f = std::clamp(0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 0.0, 1.0);
    return Color(1.0) + m * (1 - f) * (c - Color(1.0));
  }

  std::shared_ptr<const Texture> color_, transmit_, opacity_;
  std::shared_ptr<const Material> under_;
  Color ambient_;
  double diffuse_, brilliance_, phong_, phong_size_, specular_, roughness_;
  Color reflection_;
  double metallic_, reflection_metallic_, crand_, ior_;
  bool clear_;  // transmit is not a constant 0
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
                 {"metallic", ParamType::Float, 0.0,
                  "Tints the highlights by the colour, less toward grazing (POV-Ray's finish metallic)",
                  Range::non_negative()},
                 {"reflection_metallic", ParamType::Float, 0.0,
                  "Tints the mirror reflection likewise (POV-Ray's reflection { ... metallic })", Range::non_negative()},
                 {"crand", ParamType::Float, 0.0,
                  "Grain: the diffuse term of each point darkened by this much times a uniform random number "
                  "(POV-Ray's crand; the number a hash of the point)",
                  Range::non_negative()},
                 {"transmit", ParamType::Texture, 0.0,
                  "Light let through unbent (POV-Ray's colour times filter, plus transmit; above 1 it amplifies)",
                  Range::non_negative()},
                 {"opacity", ParamType::Texture, 1.0,
                  "Scales the ambient and diffuse terms of a clear surface (1 - filter - transmit, below 0 where "
                  "transmit amplifies)"},
                 {"ior", ParamType::Float, 1.0,
                  "Index of refraction inside, against 1 outside: what transmit lets through bends by it",
                  Range::positive()},
                 {"under", ParamType::Material, Default::none(),
                  "The layer beneath (POV-Ray's layered textures): seen through transmit"},
             }},
      [](const Params& p) { return std::make_unique<Phong>(p); });
}
