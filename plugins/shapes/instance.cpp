// Many placements of one group of shapes through Embree instancing: the prototype's geometry and
// acceleration structure exist once, and each placement costs a transform (a few hundred bytes),
// so ten thousand copies of a large mesh take little more memory than one.
#include "glint/contract/differentials.h"
#include "glint/contract/material.h"
#include "glint/contract/plugin.h"
#include "glint/math/sampling.h"
#include "glint/render/accel.h"

#include <cstdio>

namespace glint {
namespace {

class Instance final : public Shape {
 public:
  explicit Instance(const Params& p) : parts_(p.get_shapes("shapes")) {
    for (const auto& part : parts_) {
      if (dynamic_cast<const Instance*>(part.get()))
        p.fail("shapes", "an instance cannot hold another instance (Embree is built here with one instance level)");
      prototype_bounds_.extend(part->bounds());
      triangles_ += part->triangle_count();
      if (part->material()) part_materials_ = true;
      if (part->transparent()) transparent_ = true;
    }
    if (p.has("transforms") == p.has("grid"))
      p.fail(p.has("grid") ? "transforms" : "grid", "give either \"transforms\" (one per placement) or \"grid\"");
    const Transform to_world = p.get_transform("transform");
    if (p.has("transforms")) {
      for (const Transform& t : p.get_transforms("transforms")) placements_.push_back(to_world * t);
    } else {
      grid_placements(p, to_world);
    }
    if (placements_.empty()) p.fail("transforms", "an instance needs at least one placement");
    for (const Transform& t : placements_) bounds_.extend(t.bounds(prototype_bounds_));
  }

  void build(Accel& accel) override {
    for (const auto& part : parts_) part->build(prototype_);
    prototype_.commit();
    for (size_t i = 0; i < placements_.size(); ++i) accel.add_instance(prototype_, placements_[i], this, unsigned(i));
  }

  void fill_hit(const Ray& ray, const RawHit& raw, Hit& hit) const override {
    const Transform& m = placements_[raw.instance];
    Ray local = ray;
    local.origin = m.inverse_point(ray.origin);
    local.direction = m.inverse_vector(ray.direction);  // unnormalised: t is unchanged
    local.rx_origin = m.inverse_point(ray.rx_origin);
    local.ry_origin = m.inverse_point(ray.ry_origin);
    local.rx_direction = m.inverse_vector(ray.rx_direction);
    local.ry_direction = m.inverse_vector(ray.ry_direction);
    RawHit part_hit = raw;
    part_hit.shape = prototype_.shape(raw.geometry);
    part_hit.instance = kNoGeometry;
    part_hit.shape->fill_hit(local, part_hit, hit);
    if (!hit.material) hit.material = part_hit.shape->material();  // else the instance's own
    hit.p_error = m.point_error(hit.p, hit.p_error);
    hit.p = m.point(hit.p);
    hit.ng = glm::normalize(m.normal(hit.ng));
    const Vec3 ns = m.normal(hit.ns);
    hit.ns = glm::normalize(ns);
    hit.dndu = unit_vector_derivative(ns, m.normal(hit.dndu));
    hit.dndv = unit_vector_derivative(ns, m.normal(hit.dndv));
    hit.dpdu = m.vector(hit.dpdu);
    hit.dpdv = m.vector(hit.dpdv);
  }

  Bounds3 bounds() const override { return bounds_; }
  Json geometry_json() const override {
    Json placements = Json::array(), parts = Json::array();
    for (const Transform& t : placements_) {
      Json rows = Json::array();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) rows.push_back(t.matrix()[c][r]);  // glm is column-major
      placements.push_back(std::move(rows));
    }
    for (const auto& part : parts_) parts.push_back(part->geometry_json());
    return {{"placements", std::move(placements)}, {"parts", std::move(parts)}};
  }
  size_t triangle_count() const override { return triangles_; }  // stored once
  bool transparent() const override { return transparent_ || Shape::transparent(); }
  bool has_part_materials() const override { return part_materials_; }
  std::string summary() const override {
    char text[160];
    std::snprintf(text, sizeof text, "instance, %zu placements of %zu shape%s (%zu triangles stored once, %.3g placed)",
                  placements_.size(), parts_.size(), parts_.size() == 1 ? "" : "s", triangles_,
                  double(triangles_) * double(placements_.size()));
    return text;
  }

 private:
  // nx * ny * nz copies centred on the origin, spacing apart, each optionally turned about y by
  // a random angle (seeded, so the scene is the same every time).
  void grid_placements(const Params& p, const Transform& to_world) {
    const auto n = p.get_ints("grid");
    if (n.size() != 3) p.fail("grid", "must be three counts [nx, ny, nz]");
    if (double(n[0]) * double(n[1]) * double(n[2]) > 1e7) p.fail("grid", "places more than 10 million copies");
    const Vec3 spacing = p.get_vec3("spacing");
    const double jitter = p.get_float("rotate_jitter");
    Pcg32 rng(uint64_t(p.get_int("seed")));
    for (int64_t z = 0; z < n[2]; ++z)
      for (int64_t y = 0; y < n[1]; ++y)
        for (int64_t x = 0; x < n[0]; ++x) {
          const Vec3 cell = Vec3(double(x), double(y), double(z)) - 0.5 * Vec3(double(n[0] - 1), double(n[1] - 1),
                                                                               double(n[2] - 1));
          Transform t = Transform::translate(cell * spacing);
          if (jitter > 0) t = t * Transform::rotate(Vec3(0, 1, 0), jitter * (2 * rng.next_double() - 1));
          placements_.push_back(to_world * t);
        }
  }

  std::vector<std::shared_ptr<Shape>> parts_;
  std::vector<Transform> placements_;
  Accel prototype_;
  Bounds3 prototype_bounds_, bounds_;
  size_t triangles_ = 0;
  bool part_materials_ = false, transparent_ = false;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "instance",
             "Shapes built once and placed many times (Embree instancing): placements cost a transform each.",
             {
                 {"shapes", ParamType::Shapes, Default::required(), "The prototype: shapes in its own frame"},
                 {"transforms", ParamType::Transforms, Default::none(), "One transform per placement"},
                 {"grid", ParamType::Ints, Default::none(), "Or a grid of [nx, ny, nz] placements centred on the origin",
                  Range::at_least(1)},
                 {"spacing", ParamType::Vec3, Default::vec(1, 1, 1), "Grid cell size"},
                 {"rotate_jitter", ParamType::Float, 0.0, "Grid: turn each copy about y by up to this many degrees",
                  Range::closed(0, 180)},
                 {"seed", ParamType::Int, 0, "Grid: seed of the random turns", Range::non_negative()},
             }},
      [](const Params& p) { return std::make_unique<Instance>(p); });
}
