// An axis-aligned box in object space (any orientation through its transform), by the slab
// method (glint::clip_to_box).
#include "glint/contract/plugin.h"

namespace glint {
namespace {

class Box final : public AnalyticShape {
 public:
  explicit Box(const Params& p) : AnalyticShape(p.get_transform("transform")) {
    box_.lo = p.get_vec3("min");
    box_.hi = p.get_vec3("max");
    for (int a = 0; a < 3; ++a) {
      if (box_.lo[a] > box_.hi[a])
        p.fail("max", std::string("is below \"min\" in ") + "xyz"[a] + ": an inverted box (glint's corners are ordered)");
      if (box_.lo[a] == box_.hi[a]) p.fail("max", "the box has no volume (min and max share a coordinate)");
    }
  }

  Bounds3 object_bounds() const override { return box_; }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    double t0, t1;
    if (!clip_to_box(ray, box_, t0, t1)) return false;
    uv = Vec2(0.0);
    if (t0 > ray.tmin && t0 < tmax) t = t0;
    else if (t1 > ray.tmin && t1 < tmax) t = t1;
    else return false;
    return true;
  }

  bool closed() const override { return true; }

  // The slab interval: the line enters at t0 and leaves at t1.
  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override {
    double t0, t1;
    if (!clip_to_box(ray, box_, t0, t1)) return;
    out.push_back({t0, true, Vec2(0.0), 0});
    out.push_back({t1, false, Vec2(0.0), 0});
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2&) const override {
    LocalSurface s;
    s.p = ray.at(t);
    // The face is the one the point is nearest to, relative to the box's size.
    int face_axis = 0;
    double best = kInfinity;
    bool high = false;
    const Vec3 size = box_.hi - box_.lo;
    for (int a = 0; a < 3; ++a)
      for (bool h : {false, true}) {
        const double d = std::abs(s.p[a] - (h ? box_.hi[a] : box_.lo[a])) / size[a];
        if (d < best) best = d, face_axis = a, high = h;
      }
    s.p[face_axis] = high ? box_.hi[face_axis] : box_.lo[face_axis];  // exactly on the face
    s.p_error = double_gamma(8) * (glm::abs(s.p) + glm::abs(box_.lo) + glm::abs(box_.hi));
    s.n = Vec3(0.0);
    s.n[face_axis] = high ? 1 : -1;
    const int u = (face_axis + 1) % 3, v = (face_axis + 2) % 3;
    s.dpdu = Vec3(0.0);
    s.dpdu[u] = size[u];
    s.dpdv = Vec3(0.0);
    s.dpdv[v] = size[v];
    s.uv = Vec2((s.p[u] - box_.lo[u]) / size[u], (s.p[v] - box_.lo[v]) / size[v]);
    return s;
  }

  std::string summary() const override { return "box"; }

 private:
  Bounds3 box_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(Schema{"shape", "box", "An axis-aligned box (orient it with a transform).",
                             {
                                 {"min", ParamType::Vec3, Default::vec(-1, -1, -1), "One corner"},
                                 {"max", ParamType::Vec3, Default::vec(1, 1, 1), "The opposite corner"},
                             }},
                      [](const Params& p) { return std::make_unique<Box>(p); });
}
