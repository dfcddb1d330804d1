// A rectangular area light (any parallelogram: the edges need not be perpendicular). It emits
// the uniform radiance `color` from the side its normal cross(edge_u, edge_v) points to, or from
// both sides with two_sided (sampling, emission and ray hits: PlanarAreaLight in the core).
//
// Whitted takes one sample at u = (0.5, 0.5), the centre: the rect acts as a point light there of
// intensity L * area * cos(theta) (the same total power, pi * L * area per side), which is exact
// far from the light and overestimates near it.
#include "glint/contract/plugin.h"
#include "glint/kits/shading/area_light.h"

namespace glint {
namespace {

// The validated geometry, computed before the base class is built from it.
struct RectGeometry {
  Vec3 center, edge_u, edge_v, normal;
  double area = 0;

  explicit RectGeometry(const Params& p) {
    const Transform xf = p.get_transform("transform");
    center = xf.point(p.get_vec3("center"));
    edge_u = xf.vector(p.get_vec3("edge_u"));
    edge_v = xf.vector(p.get_vec3("edge_v"));
    const Vec3 n = glm::cross(edge_u, edge_v);
    area = glm::length(n);
    if (!(area > 0) || !std::isfinite(area)) p.fail("edge_v", "makes a rect of zero area with \"edge_u\"");
    normal = n / area;
  }
};

class RectLight final : public PlanarAreaLight {
 public:
  explicit RectLight(const Params& p) : RectLight(p, RectGeometry(p)) {}

 private:
  RectLight(const Params& p, const RectGeometry& g)
      : PlanarAreaLight(g.center, g.normal, g.area, p.get_color("color"), p.has("power") ? p.get_float("power") : -1,
                        p.get_bool("two_sided")),
        edge_u_(g.edge_u), edge_v_(g.edge_v),
        // The dual basis: (q . dual_u, q . dual_v) are q's coordinates along the edges.
        dual_u_(glm::cross(g.edge_v, g.normal) / g.area), dual_v_(glm::cross(g.normal, g.edge_u) / g.area) {}

  Vec3 point(const Vec2& u) const override { return center_ + (u.x - 0.5) * edge_u_ + (u.y - 0.5) * edge_v_; }
  bool contains(const Vec3& q) const override {
    return std::abs(glm::dot(q, dual_u_)) <= 0.5 && std::abs(glm::dot(q, dual_v_)) <= 0.5;
  }

  Vec3 edge_u_, edge_v_, dual_u_, dual_v_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Light>(
      Schema{"light", "rect", "A rectangular (parallelogram) area light emitting uniform radiance.",
             {
                 {"center", ParamType::Vec3, Default::required(), "Centre of the rect"},
                 {"edge_u", ParamType::Vec3, Default::vec(1, 0, 0), "First edge vector (full length)"},
                 {"edge_v", ParamType::Vec3, Default::vec(0, 0, 1),
                  "Second edge vector; the light shines along cross(edge_u, edge_v) (down, by default)"},
                 {"transform", ParamType::Transform, Json::array(), "Applied to the centre and the edges"},
                 {"color", ParamType::Color, 1.0, "Emitted radiance L (linear RGB)", Range::non_negative()},
                 {"power", ParamType::Float, Default::none(),
                  "Total flux in watts: when given, the radiance is color * power / (pi * area * sides), so that "
                  "each channel emits color * power",
                  Range::non_negative()},
                 {"two_sided", ParamType::Bool, false, "Emit from both faces"},
             }},
      [](const Params& p) { return std::make_unique<RectLight>(p); });
}
