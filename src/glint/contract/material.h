// One material definition, evaluated the same way by every integrator. A material reports which
// kinds of lobe it has; delta-specular lobes are enumerated (Whitted branches on them) and the
// others are evaluated and sampled (distributed and path tracing).
#pragma once

#include "glint/contract/object.h"
#include "glint/contract/params.h"
#include "glint/contract/ray.h"

#include <memory>
#include <optional>
#include <vector>

namespace glint {

struct NormalPerturbation;  // glint/kits/texturing/bump.h
class Texture;

enum Lobe : unsigned {
  kLobeNone = 0,
  kLobeDiffuse = 1u << 0,
  kLobeGlossy = 1u << 1,
  kLobeSpecular = 1u << 2,  // a delta distribution: mirror reflection or refraction
  kLobeReflection = 1u << 3,
  kLobeTransmission = 1u << 4,
  kLobeAll = ~0u,
};

// One delta lobe at a hit: the direction light arrives from and the weight it carries.
struct SpecularBranch {
  Vec3 direction{0.0};
  Color weight{0.0};
  unsigned lobe = kLobeSpecular;
  bool total_internal_reflection = false;
  double eta = 1.0;  // refraction: n_incident / n_transmitted, which ray differentials need
};

struct ScatterSample {
  Vec3 wi{0.0};
  Color weight{0.0};  // f * |cos| / pdf
  double pdf = 0.0;
  unsigned lobe = kLobeNone;
};

class Material : public Object {
 public:
  static constexpr PluginKind kKind = PluginKind::Material;

  virtual unsigned lobes() const = 0;

  // The non-delta lobes: BSDF times |cos theta_i| for light arriving from wi, seen along wo,
  // restricted to the lobes in `lobes` (e.g. diffuse only, for POV-Ray's shadowless lights).
  virtual Color eval(const Hit& hit, const Vec3& wo, const Vec3& wi, unsigned lobes) const = 0;
  Color eval(const Hit& hit, const Vec3& wo, const Vec3& wi) const { return eval(hit, wo, wi, kLobeAll); }
  // Samples the non-delta lobes (cosine-weighted by default).
  virtual std::optional<ScatterSample> sample(const Hit& hit, const Vec3& wo, const Vec2& u) const;
  virtual double pdf(const Hit& hit, const Vec3& wo, const Vec3& wi) const;

  // The delta lobes at this hit; returns how many were written (at most 2).
  virtual int specular_branches(const Hit&, const Vec3& /*wo*/, SpecularBranch* /*out*/) const { return 0; }

  // POV-Ray's ambient term, multiplied by the scene's ambient light (a Whitted-era stand-in for
  // indirect light; the path tracer ignores it).
  virtual Color ambient(const Hit&) const { return Color(0.0); }
  // What a shadow ray keeps when it passes through this surface (POV-Ray's filter and transmit);
  // black means opaque.
  virtual Color shadow_filter(const Hit&) const { return Color(0.0); }
  // Transmittance of a path of this length inside the object (absorption); 1 for none.
  virtual Color interior_transmittance(double /*distance*/) const { return Color(1.0); }
  virtual bool has_interior_absorption() const { return false; }
  // The surface's colour, for the albedo AOV.
  virtual Color albedo(const Hit&) const { return Color(0.0); }

  // Radiance the surface emits at the hit towards wo, the same in every direction: from both faces
  // (as Cycles' emission), or from the front only (the side ng points to: glTF's single-sided
  // materials, Mitsuba's and pbrt's area lights); black for a material that does not emit. Shapes
  // of an emitting material are lights (kits/shading/surface_emitter.h).
  Color emitted(const Hit& hit) const;
  bool emits() const { return emission_ != nullptr; }
  bool emits_from_both_faces() const { return emission_two_sided_; }

  // The parameters every material has (bump, normal_map, emission, ...): the registry adds them to
  // each material's schema and calls apply_base_params after the factory; Scene::intersect
  // applies the perturbation to the shading normal once per hit, for every integrator.
  static std::vector<ParamSpec> base_params();
  void apply_base_params(const Params& p);
  void set_normal_perturbation(std::shared_ptr<const NormalPerturbation> n) { perturbation_ = std::move(n); }
  const NormalPerturbation* normal_perturbation() const { return perturbation_.get(); }

 private:
  std::shared_ptr<const NormalPerturbation> perturbation_;
  std::shared_ptr<const Texture> emission_;  // null: no emission
  double emission_strength_ = 1;
  bool emission_two_sided_ = true;
};

// A material with delta lobes only (mirrors, clear dielectrics): nothing to evaluate or sample
// outside its specular branches.
class SpecularMaterial : public Material {
 public:
  Color eval(const Hit&, const Vec3&, const Vec3&, unsigned) const override { return Color(0.0); }
  std::optional<ScatterSample> sample(const Hit&, const Vec3&, const Vec2&) const override { return std::nullopt; }
  double pdf(const Hit&, const Vec3&, const Vec3&) const override { return 0; }
};

}  // namespace glint
