#include "glint/render/scene.h"

#include "glint/kits/texturing/bump.h"

#include <algorithm>
#include <cmath>

namespace glint {

void Scene::finalize() {
  for (const auto& shape : shapes_) {
    shape->build(accel_);
    if (shape->transparent()) has_transparency_ = true;
  }
  accel_.commit();
  for (const auto& light : lights_) {
    light->preprocess(*this);
    if (const Shape* s = light->emitting_shape()) emitters_[s] = light.get();
  }
  // Environment lights are the non-delta lights whose samples lie at infinity (as the transport
  // signature tells them apart from area lights).
  environment_lights_.clear();
  const Bounds3 b = bounds();
  Vec3 centre = b.empty() ? Vec3(0.0) : 0.5 * (b.lo + b.hi);
  if (!std::isfinite(centre.x + centre.y + centre.z)) centre = Vec3(0.0);  // an infinite plane
  for (const auto& light : lights_)
    if (!light->is_delta() && light->sample(centre, Vec2(0.5)).infinite) environment_lights_.push_back(light.get());
  build_light_distribution();
}

// Lights are chosen in proportion to power only where every power is finite and says how much
// light reaches the scene: lights at infinity (directional, environment) have a power that grows
// with the scene's bounds (an "infinite" plane makes it 10^14 times too large), so with one of
// them the choice is uniform.
void Scene::build_light_distribution() {
  const Bounds3 b = bounds();
  Vec3 centre = b.empty() ? Vec3(0.0) : 0.5 * (b.lo + b.hi);
  if (!std::isfinite(centre.x + centre.y + centre.z)) centre = Vec3(0.0);
  std::vector<double> weights;
  bool by_power = true;
  for (const auto& light : lights_) {
    const double p = light->power();
    if (!(p > 0) || !std::isfinite(p) || light->sample(centre, Vec2(0.5)).infinite) by_power = false;
    weights.push_back(p);
  }
  if (!by_power) std::fill(weights.begin(), weights.end(), 1.0);
  double total = 0;
  for (double w : weights) total += w;
  light_cdf_.clear();
  double running = 0;
  for (double w : weights) light_cdf_.push_back((running += w) / total);
  if (!light_cdf_.empty()) light_cdf_.back() = 1.0;
}

bool Scene::intersect_light(const Ray& ray, double tmax, double& t, Color& radiance, const Light** light) const {
  bool found = false;
  for (const auto& l : lights_) {
    double lt;
    Color lr;
    if (l->intersect(ray, tmax, lt, lr) && lt < tmax) {
      tmax = t = lt;
      radiance = lr;
      if (light) *light = l.get();
      found = true;
    }
  }
  return found;
}

Scene::LightChoice Scene::choose_light(double u) const {
  if (light_cdf_.empty()) return {};
  const size_t i = std::min(size_t(std::upper_bound(light_cdf_.begin(), light_cdf_.end(), u) - light_cdf_.begin()),
                            light_cdf_.size() - 1);
  return {lights_[i].get(), light_cdf_[i] - (i ? light_cdf_[i - 1] : 0.0)};
}

double Scene::light_probability(const Light* light) const {
  for (size_t i = 0; i < lights_.size(); ++i)
    if (lights_[i].get() == light) return light_cdf_[i] - (i ? light_cdf_[i - 1] : 0.0);
  return 0.0;
}

bool Scene::intersect(const Ray& ray, Hit& hit) const { return intersect(ray, hit, false); }

bool Scene::intersect(const Ray& ray, Hit& hit, bool shadow) const {
  RawHit raw;
  if (!accel_.intersect(ray, raw, shadow)) return false;
  hit.material = nullptr;
  raw.shape->fill_hit(ray, raw, hit);
  hit.shape = raw.shape;
  hit.primitive = int(raw.primitive);
  hit.time = ray.time;
  if (!hit.material) hit.material = raw.shape->material();  // a composite may name its part's
  hit.wo = -glm::normalize(ray.direction);
  hit.front_face = glm::dot(ray.direction, hit.ng) < 0;
  hit.compute_differentials(ray);
  perturb_shading_normal(hit);  // bump and normal maps, the same for every integrator
  return true;
}

bool Scene::occluded(const Ray& ray) const { return accel_.occluded(ray); }

Color Scene::background_seen(const Vec3& direction) const {
  const Vec3 d = glm::normalize(direction);
  Hit hit;
  hit.p = hit.p_object = d;
  hit.ng = hit.ns = -d;
  hit.wo = -d;
  hit.uv = Vec2(0.5 + std::atan2(d.x, -d.z) / (2 * kPi), std::acos(std::clamp(d.y, -1.0, 1.0)) / kPi);
  return background_texture->evaluate(hit);
}

Color Scene::escaped(const Ray& ray) const {
  if (environment_lights_.empty()) return background_texture ? background_seen(ray.direction) : background;
  Color L(0.0);
  for (const Light* light : environment_lights_) L += light->escaped(ray);
  return L;
}

Color Scene::transmittance(const Hit& from, const LightSample& light) const {
  Ray ray = light.infinite ? from.spawn(light.wi) : from.spawn_to(light.position);
  // Most shadow rays reach their light: one occlusion query settles them. Only blocked rays in
  // scenes with transparent surfaces walk from surface to surface.
  if (!occluded(ray)) return Color(1.0);
  if (!has_transparency_) return Color(0.0);
  Color t(1.0);
  for (int crossings = 0; crossings < 256; ++crossings) {
    Hit hit;
    if (!intersect(ray, hit, true)) return t;  // only what casts shadows
    const Material* m = hit.material;
    const Color filter = m ? m->shadow_filter(hit) : Color(0.0);
    if (is_black(filter)) return Color(0.0);
    t *= filter;
    if (!hit.front_face && m->has_interior_absorption())
      t *= m->interior_transmittance(hit.t * glm::length(ray.direction));
    if (max_component(t) < 1.0 / 255) return Color(0.0);  // POV-Ray's adc_bailout
    const Ray next = light.infinite ? hit.spawn(light.wi) : hit.spawn_to(light.position);
    ray = next;
  }
  return Color(0.0);
}

Bounds3 Scene::bounds() const {
  Bounds3 b;
  for (const auto& s : shapes_) b.extend(s->bounds());
  return b;
}

}  // namespace glint
