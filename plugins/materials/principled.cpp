// glTF 2.0's metallic-roughness material (its specification, appendix B, and
// KHR_materials_specular), reflection only, with the energy single scattering loses put back
// (docs/principled.md):
//   metal       F0 = base colour, F90 = 1
//   dielectric  F0 = min(((ior - 1) / (ior + 1))^2 specular_color, 1) specular, F90 = specular,
//               over a Lambertian base of the base colour
// mixed by `metallic`. Every part shares one GGX lobe (alpha = roughness^2, height-correlated
// Smith masking, Schlick's Fresnel at wo.m), sampled from the normals visible from wo:
//   f_spec = F D G2 / (4 |n.wo| |n.wi|)
// Kulla and Conty's multiple-scattering lobe adds, for each Fresnel pair,
//   f_ms = F_ms (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - E_avg)),
//   F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)),  F_avg = (20 F0 + F90) / 21,
// so that a white lobe (F0 = F90 = 1) reflects everything at every angle. The base sees what
// the dielectric coating leaves, E_d(mu) = F0 A(mu) + F90 B(mu) + F_ms (1 - E(mu)), on the way in
// and on the way out:
//   f_base = base (1 - E_d(mu_o)) (1 - E_d(mu_i)) / (pi (1 - E_d,avg)),
// which is reciprocal and makes a white dielectric reflect everything too. The cosine-shaped
// parts (f_ms, f_base) are sampled by the cosine, chosen against the GGX lobe by their albedos.
// Roughness below 0.01, given as a constant, is a perfect mirror coating: a delta branch of
// weight F(n.wo), which Whitted traces.
#include "glint/contract/plugin.h"
#include "glint/math/microfacet.h"
#include "glint/math/microfacet_albedo.h"
#include "glint/math/optics.h"
#include "glint/math/sampling.h"

namespace glint {
namespace {

constexpr double kMirrorRoughness = 0.01;

const Texture* constant_or_null(const std::shared_ptr<const Texture>& t) {
  return dynamic_cast<const ConstantTexture*>(t.get());
}

Color schlick(const Color& f0, const Color& f90, double cos_theta) {
  return f0 + (f90 - f0) * std::pow(std::clamp(1 - cos_theta, 0.0, 1.0), 5);
}

// Kulla and Conty's F_ms for one Fresnel pair, per channel.
Color multiple_scattering_fresnel(const Color& f0, const Color& f90, double e_avg) {
  const Color f_avg = (20.0 * f0 + f90) / 21.0;
  return f_avg * f_avg * e_avg / (1.0 - f_avg * (1.0 - e_avg));
}

// The lobes of one hit, with everything the textures decide evaluated once.
struct Lobes {
  double roughness = 0;
  Color f0{0.0}, f90{0.0};  // of the one GGX lobe, metal and dielectric mixed
  Color ms{0.0};            // F_ms of the multiple-scattering lobe, mixed
  SchlickAlbedo albedo_o;   // the table at mu_o
  double e_avg = 0;
  // The base: its weight (1 - metallic) base / (pi (1 - E_d,avg)), and what E_d takes of it.
  Color base_weight{0.0}, coating_left{1.0};  // coating_left = 1 - E_d,avg
  Color dielectric_f0{0.0}, dielectric_f90{0.0}, dielectric_ms{0.0};

  Color dielectric_albedo(const SchlickAlbedo& e) const {
    return dielectric_f0 * e.a + dielectric_f90 * e.b + dielectric_ms * (1.0 - e.total());
  }
  double ms_norm(const SchlickAlbedo& ei) const {
    return (1 - albedo_o.total()) * (1 - ei.total()) / (kPi * std::max(1e-12, 1 - e_avg));
  }
};

class Principled final : public Material {
 public:
  explicit Principled(const Params& p)
      : base_color_(p.get_texture("base_color")),
        metallic_(p.get_texture("metallic")),
        roughness_(p.get_texture("roughness")),
        metallic_roughness_(p.get_texture("metallic_roughness")),
        specular_(p.get_texture("specular")),
        specular_color_(p.get_texture("specular_color")),
        f0_from_ior_(sqr((p.get_float("ior") - 1) / (p.get_float("ior") + 1))) {
    const auto* r = constant_or_null(roughness_);
    const auto* mr = constant_or_null(metallic_roughness_);
    mirror_ = r && mr && r->evaluate(Hit{}).x * mr->evaluate(Hit{}).y < kMirrorRoughness;
    const auto* m = constant_or_null(metallic_);
    pure_metal_ = m && mr && m->evaluate(Hit{}).x * mr->evaluate(Hit{}).z >= 1;
  }

  unsigned lobes() const override {
    return (mirror_ ? kLobeSpecular : kLobeGlossy) | kLobeReflection | (pure_metal_ ? 0u : kLobeDiffuse);
  }

  Color eval(const Hit& hit, const Vec3& wo, const Vec3& wi, unsigned lobes) const override {
    const ShadingFrame f(hit.facing_normal());
    const Vec3 lo = f.to_local(wo), li = f.to_local(wi);
    if (lo.z <= 0 || li.z <= 0) return Color(0.0);
    const Lobes l = lobes_at(hit, lo.z);
    const SchlickAlbedo ei = GgxAlbedoTable::get().at(li.z, l.roughness);
    Color result(0.0);
    if (lobes & kLobeGlossy) {
      if (!mirror_) {
        const GgxDistribution ggx(sqr(l.roughness));
        const Vec3 m = glm::normalize(lo + li);
        result += schlick(l.f0, l.f90, glm::dot(lo, m)) * (ggx.d(m) * ggx.g2(lo, li) / (4 * lo.z));
      }
      result += l.ms * (l.ms_norm(ei) * li.z);
    }
    if (lobes & kLobeDiffuse)
      result += l.base_weight * (1.0 - l.dielectric_albedo(l.albedo_o)) * (1.0 - l.dielectric_albedo(ei)) * li.z;
    return result;
  }

  std::optional<ScatterSample> sample(const Hit& hit, const Vec3& wo, const Vec2& u) const override {
    const ShadingFrame f(hit.facing_normal());
    const Vec3 lo = f.to_local(wo);
    if (lo.z <= 0) return std::nullopt;
    const Lobes l = lobes_at(hit, lo.z);
    const double p = glossy_probability(l);
    Vec3 li;
    if (u.x < p) {
      const GgxDistribution ggx(sqr(l.roughness));
      const Vec3 m = ggx.sample_visible(lo, Vec2(u.x / p, u.y));
      li = 2 * glm::dot(lo, m) * m - lo;
    } else {
      li = sample_cosine_hemisphere(Vec2((u.x - p) / (1 - p), u.y));
    }
    if (li.z <= 0) return std::nullopt;
    ScatterSample s;
    s.wi = f.to_world(li);
    s.pdf = pdf_local(l, p, lo, li);
    if (!(s.pdf > 0)) return std::nullopt;
    s.weight = eval(hit, wo, s.wi, kLobeAll) / s.pdf;
    s.lobe = lobes() & (kLobeGlossy | kLobeDiffuse);
    return s;
  }

  double pdf(const Hit& hit, const Vec3& wo, const Vec3& wi) const override {
    const ShadingFrame f(hit.facing_normal());
    const Vec3 lo = f.to_local(wo), li = f.to_local(wi);
    if (lo.z <= 0 || li.z <= 0) return 0.0;
    const Lobes l = lobes_at(hit, lo.z);
    return pdf_local(l, glossy_probability(l), lo, li);
  }

  int specular_branches(const Hit& hit, const Vec3& wo, SpecularBranch* out) const override {
    if (!mirror_) return 0;
    const Vec3 n = hit.facing_normal();
    const double cos_o = glm::dot(wo, n);
    if (cos_o <= 0) return 0;
    const Lobes l = lobes_at(hit, cos_o);
    out[0].direction = reflect(-wo, n);
    out[0].weight = schlick(l.f0, l.f90, cos_o);
    out[0].lobe = kLobeSpecular | kLobeReflection;
    return 1;
  }

  Color albedo(const Hit& hit) const override { return base_color_->evaluate(hit); }

 private:
  Lobes lobes_at(const Hit& hit, double mu_o) const {
    const GgxAlbedoTable& table = GgxAlbedoTable::get();
    const Color packed = metallic_roughness_->evaluate(hit);  // glTF: metal in blue, roughness in green
    const double metallic = std::clamp(metallic_->evaluate(hit).x * packed.z, 0.0, 1.0);
    Lobes l;
    l.roughness = mirror_ ? 0.0 : std::clamp(roughness_->evaluate(hit).x * packed.y, 0.0, 1.0);
    const Color base = base_color_->evaluate(hit);
    const double specular = specular_->evaluate(hit).x;
    l.dielectric_f0 = glm::min(f0_from_ior_ * specular_color_->evaluate(hit), Color(1.0)) * specular;
    l.dielectric_f90 = Color(specular);
    l.f0 = glm::mix(l.dielectric_f0, base, metallic);
    l.f90 = glm::mix(l.dielectric_f90, Color(1.0), metallic);
    l.albedo_o = table.at(mu_o, l.roughness);
    const SchlickAlbedo avg = table.average(l.roughness);
    l.e_avg = avg.total();
    if (!mirror_) {
      l.dielectric_ms = multiple_scattering_fresnel(l.dielectric_f0, l.dielectric_f90, l.e_avg);
      l.ms = glm::mix(l.dielectric_ms, multiple_scattering_fresnel(base, Color(1.0), l.e_avg), metallic);
    }
    const Color coating_avg = l.dielectric_f0 * avg.a + l.dielectric_f90 * avg.b + l.dielectric_ms * (1.0 - l.e_avg);
    l.coating_left = glm::max(1.0 - coating_avg, Color(1e-12));
    l.base_weight = (1 - metallic) * base / (kPi * l.coating_left);
    return l;
  }

  // The chance of sampling the GGX lobe rather than the cosine: its share of the albedo at wo.
  double glossy_probability(const Lobes& l) const {
    if (mirror_) return 0;  // the delta branch is traced apart
    const double glossy = average(l.f0 * l.albedo_o.a + l.f90 * l.albedo_o.b);
    const double diffuse = average(l.ms) * (1 - l.albedo_o.total()) +
                           average(l.base_weight * kPi * l.coating_left * (1.0 - l.dielectric_albedo(l.albedo_o)));
    if (glossy + diffuse <= 0) return 0.5;
    return glossy / (glossy + diffuse);
  }

  double pdf_local(const Lobes& l, double p, const Vec3& lo, const Vec3& li) const {
    double pdf = (1 - p) * cosine_hemisphere_pdf(li.z);
    if (!mirror_ && p > 0) {
      const GgxDistribution ggx(sqr(l.roughness));
      const Vec3 m = glm::normalize(lo + li);
      pdf += p * ggx.visible_pdf(lo, m) / (4 * glm::dot(lo, m));
    }
    return pdf;
  }

  std::shared_ptr<const Texture> base_color_, metallic_, roughness_, metallic_roughness_, specular_, specular_color_;
  double f0_from_ior_;
  bool mirror_ = false, pure_metal_ = false;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Material>(
      Schema{"material", "principled",
             "glTF 2.0's metallic-roughness material with energy compensation (reflection only).",
             {
                 {"base_color", ParamType::Texture, Default::vec(0.8, 0.8, 0.8),
                  "Diffuse colour of a dielectric, F0 of a metal", Range::closed(0, 1)},
                 {"metallic", ParamType::Texture, 0.0, "0: dielectric, 1: metal (first channel)", Range::closed(0, 1)},
                 {"roughness", ParamType::Texture, 0.5, "GGX roughness, alpha = roughness^2 (first channel)",
                  Range::closed(0, 1)},
                 {"metallic_roughness", ParamType::Texture, 1.0,
                  "glTF's packed texture: blue scales metallic, green scales roughness", Range::closed(0, 1)},
                 {"ior", ParamType::Float, 1.5, "Index of refraction of the dielectric", Range::at_least(1)},
                 {"specular", ParamType::Texture, 1.0, "Strength of the dielectric reflection (KHR_materials_specular)",
                  Range::closed(0, 1)},
                 {"specular_color", ParamType::Texture, 1.0, "Tint of the dielectric F0 (KHR_materials_specular)",
                  Range::non_negative()},
             }},
      [](const Params& p) { return std::make_unique<Principled>(p); });
}
