#include "glint/scene.h"

namespace glint {

void Scene::finalize() {
  for (const auto& shape : shapes_) {
    shape->build(accel_);
    if (shape->transparent()) has_transparency_ = true;
  }
  accel_.commit();
  for (const auto& light : lights_) light->preprocess(*this);
}

bool Scene::intersect(const Ray& ray, Hit& hit) const {
  RawHit raw;
  if (!accel_.intersect(ray, raw)) return false;
  hit.material = nullptr;
  raw.shape->fill_hit(ray, raw, hit);
  hit.shape = raw.shape;
  hit.primitive = int(raw.primitive);
  if (!hit.material) hit.material = raw.shape->material();  // a composite may name its part's
  hit.wo = -glm::normalize(ray.direction);
  hit.front_face = glm::dot(ray.direction, hit.ng) < 0;
  return true;
}

bool Scene::occluded(const Ray& ray) const { return accel_.occluded(ray); }

Color Scene::transmittance(const Hit& from, const LightSample& light) const {
  Ray ray = light.infinite ? from.spawn(light.wi) : from.spawn_to(light.position);
  // Most shadow rays reach their light: one occlusion query settles them. Only blocked rays in
  // scenes with transparent surfaces walk from surface to surface.
  if (!occluded(ray)) return Color(1.0);
  if (!has_transparency_) return Color(0.0);
  Color t(1.0);
  for (int crossings = 0; crossings < 256; ++crossings) {
    Hit hit;
    if (!intersect(ray, hit)) return t;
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
