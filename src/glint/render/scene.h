// A built scene: camera, shapes in one acceleration structure, lights, and the settings the
// integrator reads. Read-only while rendering.
#pragma once

#include "glint/contract/camera.h"
#include "glint/contract/integrator.h"
#include "glint/contract/light.h"
#include "glint/contract/material.h"
#include "glint/contract/shape.h"
#include "glint/contract/texture.h"
#include "glint/render/accel.h"
#include "glint/render/film.h"
#include "glint/render/fog.h"
#include "glint/render/ray_counts.h"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace glint {

class Scene {
 public:
  Scene() = default;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Builds the acceleration structure and lets lights see the scene. Call once, after adding.
  void finalize();

  bool intersect(const Ray& ray, Hit& hit) const;
  bool occluded(const Ray& ray) const;
  // What reaches p from a light sample through the scene: 0 behind an opaque object, the product
  // of filters and interior absorption through transparent ones (POV-Ray's shadow rule: no
  // refraction on the way).
  Color transmittance(const Hit& from, const LightSample& light) const;
  // The radiance a ray leaving the scene sees: the sum of the environment lights' (Light::escaped),
  // or the background colour in a scene without environment lights. Every integrator calls it.
  Color escaped(const Ray& ray) const;
  // The background texture's radiance in a direction (background_texture must be set).
  Color background_seen(const Vec3& direction) const;

  // The nearest area light a ray meets in (ray.tmin, tmax), the radiance it sends back along the
  // ray, and which light it is. Lights are not in the acceleration structure and block nothing.
  bool intersect_light(const Ray& ray, double tmax, double& t, Color& radiance, const Light** light) const;

  // One light for a light sample, chosen by u in [0, 1): in proportion to power() when every
  // light reports a finite power and none is at infinity, uniformly otherwise (POV-Ray's
  // no-falloff lights have no power; a directional light's depends on the scene's bounds).
  // light is null in a scene without lights.
  struct LightChoice {
    const Light* light = nullptr;
    double probability = 0.0;
  };
  LightChoice choose_light(double u) const;
  // The probability choose_light gives this light (0 for a light not in the scene), for MIS.
  double light_probability(const Light* light) const;

  // The light an emitting shape is (SurfaceEmitter); null for a shape no light samples.
  const Light* emitter_of(const Shape* shape) const {
    const auto it = emitters_.find(shape);
    return it == emitters_.end() ? nullptr : it->second;
  }

  const Camera& camera() const { return *camera_; }
  const Integrator& integrator() const { return *integrator_; }
  const std::vector<std::shared_ptr<Light>>& lights() const { return lights_; }
  const std::vector<std::shared_ptr<Shape>>& shapes() const { return shapes_; }
  Bounds3 bounds() const;

  FilmSettings film;
  Color background{0.0};
  // A background that varies with direction (POV-Ray's sky_sphere): evaluated with p and
  // p_object the unit direction and uv its lat-long coordinates. Replaces the colour; lights
  // nothing directly.
  std::shared_ptr<const Texture> background_texture;
  Color ambient_light{1.0};
  Fog fog;  // POV-Ray's fog layers, if any
  // L, the radiance the ray brings from its hit at t (kInfinity: from outside the scene), as it
  // arrives through the fog.
  Color through_fog(const Ray& ray, double t, const Color& L) const {
    if (fog.empty()) return L;
    const double speed = glm::length(ray.direction);
    return fog.over(ray.origin, ray.direction / speed, t * speed).apply(L);
  }
  // The same from a surface hit. A ray that ran inside a transparent solid met no fog there:
  // POV-Ray's objects are solid unless declared hollow (glint has no hollow objects).
  Color through_fog(const Ray& ray, const Hit& hit, const Color& L) const {
    return fog_free(hit) ? L : through_fog(ray, hit.t, L);
  }
  static bool fog_free(const Hit& hit) {
    return !hit.front_face && hit.material && (hit.material->lobes() & kLobeTransmission);
  }
  // What the fog leaves of a light sample's light on its way from the light to p: the factor a
  // ray meeting the same light would get, so that estimators combined by MIS agree.
  Color fog_on_light_sample(const Vec3& p, const LightSample& ls) const {
    if (fog.empty()) return Color(1.0);
    return fog.over(p, ls.wi, ls.infinite ? kInfinity : glm::length(ls.position - p)).multiply;
  }
  std::string source;  // the scene file
  std::string hash;    // of the scene's text after --set, and of every file it includes
  std::vector<std::filesystem::path> inputs;  // the files it was built from, for --resume
  // How long each step of loading took, in seconds, and the rays the integrator's pre-pass
  // (photons, light paths) traced: --stats reports them.
  struct LoadTimes {
    double parse = 0, build = 0, bvh = 0, prepass = 0;
    RayCounts prepass_rays;
  };
  LoadTimes load_times;

  void set_camera(std::shared_ptr<const Camera> c) { camera_ = std::move(c); }
  void set_integrator(std::shared_ptr<const Integrator> i) { integrator_ = std::move(i); }
  void add_light(std::shared_ptr<Light> l) { lights_.push_back(std::move(l)); }
  void add_shape(std::shared_ptr<Shape> s) { shapes_.push_back(std::move(s)); }
  std::map<std::string, std::shared_ptr<const Material>> materials;

 private:
  // shadow: only the shapes that cast shadows, as a shadow ray sees the scene.
  bool intersect(const Ray& ray, Hit& hit, bool shadow) const;
  std::shared_ptr<const Camera> camera_;
  std::shared_ptr<const Integrator> integrator_;
  std::vector<std::shared_ptr<Light>> lights_;
  std::vector<std::shared_ptr<Shape>> shapes_;
  void build_light_distribution();

  Accel accel_;
  bool has_transparency_ = false;
  std::vector<const Light*> environment_lights_;  // non-delta lights at infinity
  std::unordered_map<const Shape*, const Light*> emitters_;
  std::vector<double> light_cdf_;  // of choose_light; light_cdf_[i] = P(index <= i)
};

}  // namespace glint
