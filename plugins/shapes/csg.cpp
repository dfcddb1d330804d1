// Constructive solid geometry with POV-Ray's semantics (docs/povray_model.md, CSG):
//   union         keeps every surface of every operand, inner ones included;
//   merge         keeps the parts of each surface that lie outside all other operands;
//   intersection  keeps the parts of each surface that lie inside all other operands;
//   difference    the first operand, inside none of the others (the others' normals flip);
//   inverse       swaps inside and outside (every normal flips; an inverted union keeps what merge does).
//
// The operands' crossings of the ray's whole line are merged in order of t while each operand's
// inside state is tracked, so the state is known everywhere on the line, wherever the ray starts:
// a ray spawned on the surface cannot mistake which side it is on. Crossings closer than a
// tolerance far above rounding (coplanar faces of different operands) are taken as one event,
// and count only where the composite's own state changes: a box minus a box sharing its face
// has no skin over the hole.
//
// A csg is closed, so it lists its own crossings and nests. Its crossings carry, in uv.x and part,
// the index of the leaf operand (numbered depth first) that made them; its surface finds that
// leaf's crossing again to get the leaf's own uv. Crossing::entering of a composite means "inside
// after this crossing": union's inner surfaces do not change it.
#include "glint/contract/plugin.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace glint {
namespace {

// An inverted solid is unbounded; like a plane, it ends where POV-Ray stops rays.
constexpr double kExtent = 1e7;
// Crossings of different operands closer than this (relative to the distance from the ray's
// origin) are one event: far above the rounding of coplanar faces, far below any real feature.
constexpr double kCoplanar = 1e-9;

enum class Operation { Union, Merge, Intersection, Difference, Clip };

Operation parse_operation(const std::string& s) {
  if (s == "union") return Operation::Union;
  if (s == "merge") return Operation::Merge;
  if (s == "intersection") return Operation::Intersection;
  if (s == "clip") return Operation::Clip;
  return Operation::Difference;
}

const char* operation_name(Operation op) {
  switch (op) {
    case Operation::Union: return "union";
    case Operation::Merge: return "merge";
    case Operation::Intersection: return "intersection";
    case Operation::Difference: return "difference";
    case Operation::Clip: return "clip";
  }
  return "";
}

Bounds3 extent_box() { return {Vec3(-kExtent), Vec3(kExtent)}; }

class Csg final : public AnalyticShape {
 public:
  explicit Csg(const Params& p)
      : AnalyticShape(p.get_transform("transform")), op_(parse_operation(p.get_string("operation"))),
        inverse_(p.get_bool("inverse")) {
    const auto shapes = p.get_shapes("shapes");
    for (size_t i = 0; i < shapes.size(); ++i) {
      auto* analytic = dynamic_cast<AnalyticShape*>(shapes[i].get());
      if (!analytic || !analytic->closed())
        throw SceneError(p.location("shapes", i),
                         "csg operand " + std::to_string(i) + " (" + shapes[i]->summary() + ") is " +
                             (analytic ? "an open surface" : "not an analytic shape") +
                             ": CSG takes closed solids (sphere, box, torus, plane, closed cylinder and cone, csg)");
      leaf_offset_.push_back(leaf_count_);
      const auto* nested = dynamic_cast<const Csg*>(analytic);
      leaf_count_ += nested ? nested->leaf_count_ : 1;
      operands_.push_back(std::shared_ptr<AnalyticShape>(shapes[i], analytic));
    }
  }

  bool closed() const override { return true; }

  Bounds3 object_bounds() const override {
    if (inverse_) return extent_box();
    Bounds3 surfaces;  // every surface of the composite is a surface of an operand (a clip's: the first's)
    for (size_t k = 0; k < (op_ == Operation::Clip ? 1 : operands_.size()); ++k) surfaces.extend(operands_[k]->bounds());
    // ...and lies in every solid it is intersected with.
    Bounds3 b = surfaces;
    for (size_t k = 0; k < operands_.size(); ++k)
      if (op_ == Operation::Intersection || (op_ == Operation::Clip && k > 0) ||
          (op_ == Operation::Difference && k == 0))
        b = overlap(b, solid_bounds(k));
    for (int a = 0; a < 3; ++a)  // an empty overlap: no surface at all, any small box will do
      if (b.lo[a] > b.hi[a]) b.lo[a] = b.hi[a] = 0.5 * (b.lo[a] + b.hi[a]);
    return b;
  }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    std::vector<Crossing> list;
    crossings_object(ray, list);
    for (const Crossing& c : list)
      if (c.t > ray.tmin && c.t < tmax) {
        t = c.t;
        uv = c.uv;
        return true;
      }
    return false;
  }

  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override;

  LocalSurface surface_object(const Ray& ray, double t, const Vec2& uv) const override {
    const int leaf = int(uv.x);
    const size_t k = size_t(std::upper_bound(leaf_offset_.begin(), leaf_offset_.end(), leaf) - leaf_offset_.begin()) - 1;
    const int sub = leaf - leaf_offset_[k];
    // The operand's crossing that made this hit: the same ray gives the same t, bit for bit.
    std::vector<Crossing> list;
    operands_[k]->crossings(ray, list);
    const Crossing* found = nullptr;
    for (const Crossing& c : list)
      if (c.part == sub && (!found || std::abs(c.t - t) < std::abs(found->t - t))) found = &c;
    LocalSurface s = operands_[k]->surface(ray, t, found ? found->uv : Vec2(0.0));
    if (subtracted(k) != inverse_) s.n = -s.n, s.dndu = -s.dndu, s.dndv = -s.dndv;
    if (!s.material) s.material = operands_[k]->material();
    return s;
  }

  bool has_part_materials() const override {
    return std::all_of(operands_.begin(), operands_.end(),
                       [](const auto& o) { return o->material() || o->has_part_materials(); });
  }

  bool transparent() const override {
    return Shape::transparent() ||
           std::any_of(operands_.begin(), operands_.end(), [](const auto& o) { return o->transparent(); });
  }

  std::string summary() const override {
    char text[96];
    std::snprintf(text, sizeof text, "csg %s%s of %zu shapes (%d leaves)", inverse_ ? "inverse " : "", operation_name(op_),
                  operands_.size(), leaf_count_);
    return text;
  }

 private:
  static Bounds3 overlap(const Bounds3& a, const Bounds3& b) { return {glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)}; }

  // A bound on operand k's solid. A plane's bounds are flat (they bound its surface); its solid
  // is a half-space.
  Bounds3 solid_bounds(size_t k) const {
    const Bounds3 b = operands_[k]->bounds();
    for (int a = 0; a < 3; ++a)
      if (!(b.lo[a] < b.hi[a])) return extent_box();
    return b;
  }

  bool subtracted(size_t k) const { return op_ == Operation::Difference && k > 0; }

  // Whether the composite (before inverse) is inside, given how many operands are and the first's state.
  bool combine(size_t inside, bool first_inside) const {
    switch (op_) {
      case Operation::Union:
      case Operation::Merge: return inside > 0;
      case Operation::Intersection:
      case Operation::Clip: return inside == operands_.size();
      case Operation::Difference: return first_inside && inside == 1;
    }
    return false;
  }

  Operation op_;
  bool inverse_;
  std::vector<std::shared_ptr<AnalyticShape>> operands_;
  std::vector<int> leaf_offset_;  // the first leaf index of each operand
  int leaf_count_ = 0;
};

void Csg::crossings_object(const Ray& ray, std::vector<Crossing>& out) const {
  const size_t n = operands_.size();
  std::vector<Crossing> all;
  std::vector<size_t> begin(n + 1, 0);
  std::vector<char> inside(n, 0);
  size_t inside_count = 0;
  for (size_t k = 0; k < n; ++k) {
    begin[k] = all.size();
    operands_[k]->crossings(ray, all);
    // Before its first crossing a solid's line is outside, unless that crossing leaves it.
    if (all.size() > begin[k] && !all[begin[k]].entering) inside[k] = 1, ++inside_count;
  }
  begin[n] = all.size();
  std::vector<std::pair<size_t, size_t>> events;  // (index into all, operand), in order of t
  events.reserve(all.size());
  for (size_t k = 0; k < n; ++k)
    for (size_t i = begin[k]; i < begin[k + 1]; ++i)
      if (!std::isnan(all[i].t)) events.emplace_back(i, k);
  std::stable_sort(events.begin(), events.end(),
                   [&](const auto& a, const auto& b) { return all[a.first].t < all[b.first].t; });

  const bool keep_inner = op_ == Operation::Union && !inverse_;
  auto state = [&]() { return combine(inside_count, inside[0]) != inverse_; };
  // The composite's state if operand k alone were (or were not) inside.
  auto state_with = [&](size_t k, bool v) {
    const size_t count = inside_count - inside[k] + (v ? 1 : 0);
    return combine(count, k == 0 ? v : bool(inside[0])) != inverse_;
  };
  auto emit = [&](size_t event, bool after) {
    const auto [i, k] = events[event];
    const int leaf = leaf_offset_[k] + all[i].part;
    out.push_back({all[i].t, after, Vec2(leaf, 0), leaf});
  };
  const size_t first_out = out.size();
  const bool initial = state();
  const double origin_t = glm::length(ray.origin) / glm::length(ray.direction);

  for (size_t g = 0; g < events.size();) {
    size_t e = g + 1;
    while (e < events.size()) {
      const double prev = all[events[e - 1].first].t, next = all[events[e].first].t;
      if (!std::isfinite(prev) || !(next - prev <= kCoplanar * (std::abs(prev) + origin_t))) break;
      ++e;
    }
    const bool before = state();
    if (e == g + 1) {
      const auto [i, k] = events[g];
      const bool was = inside[k], now = all[i].entering;
      // POV-Ray's rule: a surface counts where the composite depends on this operand. An inner
      // surface of a nested union (its state unchanged) counts only where that operand adds solid.
      const bool relevant = state_with(k, false) != state_with(k, true);
      const bool inner = was == now;
      inside_count += int(now) - int(was);
      inside[k] = now;
      const bool after = state();
      // A clip keeps the first operand's surface only, where the clippers hold it.
      const bool keep = op_ == Operation::Clip ? k == 0 && relevant
                                               : keep_inner || (relevant && (!inner || subtracted(k) == inverse_));
      if (keep && (before || after)) emit(g, after);
    } else {
      // One event of several coplanar crossings: it counts where the composite's state changes,
      // on the surface of an operand whose crossing alone would change it.
      size_t chosen = g;
      bool found = false;
      for (size_t j = g; j < e && !found; ++j) {
        const auto [i, k] = events[j];
        if (state_with(k, all[i].entering) != before && (op_ != Operation::Clip || k == 0)) chosen = j, found = true;
      }
      for (size_t j = g; j < e; ++j) {
        const auto [i, k] = events[j];
        inside_count += int(all[i].entering) - int(inside[k]);
        inside[k] = all[i].entering;
      }
      const bool after = state();
      if (keep_inner) {
        if (before || after)
          for (size_t j = g; j < e; ++j) emit(j, after);
      } else if (after != before && (found || op_ != Operation::Clip)) {
        emit(chosen, after);
      }
    }
    g = e;
  }
  // A line that starts inside must say so to a parent that reads the first crossing.
  if (initial && (out.size() == first_out || out[first_out].entering))
    out.insert(out.begin() + first_out, Crossing{-kInfinity, true, Vec2(0.0), 0});
}

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "csg",
             "Constructive solid geometry of closed shapes (POV-Ray's union, merge, intersection, difference, "
             "and clipped_by).",
             {
                 {"operation", ParamType::String, Default::required(),
                  "union (every surface), merge (outer surfaces only), intersection, or difference (the first "
                  "minus all the others), or clip (the first's surface where it lies inside all the others, "
                  "POV-Ray's clipped_by)",
                  {},
                  {"union", "merge", "intersection", "difference", "clip"}},
                 {"shapes", ParamType::Shapes, Default::required(),
                  "The operands: closed shapes (sphere, box, torus, plane, cylinder, cone, csg)"},
                 {"inverse", ParamType::Bool, false, "Swap inside and outside (POV-Ray's inverse)"},
             }},
      [](const Params& p) { return std::make_unique<Csg>(p); });
}
