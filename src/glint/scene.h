// A built scene: camera, shapes in one acceleration structure, lights, and the settings the
// integrator reads. Read-only while rendering.
#pragma once

#include "glint/accel.h"
#include "glint/camera.h"
#include "glint/film.h"
#include "glint/integrator.h"
#include "glint/light.h"
#include "glint/material.h"
#include "glint/shape.h"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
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

  const Camera& camera() const { return *camera_; }
  const Integrator& integrator() const { return *integrator_; }
  const std::vector<std::shared_ptr<Light>>& lights() const { return lights_; }
  const std::vector<std::shared_ptr<Shape>>& shapes() const { return shapes_; }
  Bounds3 bounds() const;

  FilmSettings film;
  Color background{0.0};
  Color ambient_light{1.0};
  uint64_t seed = 0;
  std::string source;  // the scene file
  std::string hash;    // of the scene's text after --set, and of every file it includes
  std::vector<std::filesystem::path> inputs;  // the files it was built from, for --resume

  void set_camera(std::shared_ptr<const Camera> c) { camera_ = std::move(c); }
  void set_integrator(std::shared_ptr<const Integrator> i) { integrator_ = std::move(i); }
  void add_light(std::shared_ptr<Light> l) { lights_.push_back(std::move(l)); }
  void add_shape(std::shared_ptr<Shape> s) { shapes_.push_back(std::move(s)); }
  std::map<std::string, std::shared_ptr<const Material>> materials;

 private:
  std::shared_ptr<const Camera> camera_;
  std::shared_ptr<const Integrator> integrator_;
  std::vector<std::shared_ptr<Light>> lights_;
  std::vector<std::shared_ptr<Shape>> shapes_;
  Accel accel_;
  bool has_transparency_ = false;
};

}  // namespace glint
