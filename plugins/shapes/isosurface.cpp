// An implicit surface f(x, y, z) = threshold of any expression (docs/expressions.md), inside
// where f < threshold, within a container box or sphere (POV-Ray's isosurface). Along a ray,
// g(t) = f - threshold changes no faster than max_gradient per unit of length, so from a point
// where |g| = a the next a / max_gradient contain no root: the ray steps by that much (at least
// `accuracy`) until g changes sign, then bisects the last step down to `accuracy`. Where the
// solid reaches the container, the container's face is the surface, unless the shape is open.
// As in POV-Ray, a max_gradient below the function's true one can miss thin parts.
#include "glint/contract/plugin.h"
#include "glint/kits/geometry/clip_box_face.h"
#include "glint/kits/texturing/expression_param.h"

#include <sstream>

namespace glint {
namespace {

constexpr int kMaxSteps = 1 << 16;  // a ray that takes more is given up as a miss

class Isosurface final : public AnalyticShape {
 public:
  explicit Isosurface(const Params& p)
      : AnalyticShape(p.get_transform("transform")),
        inputs_(get_expression_inputs(p)), f_(get_expression(p, int(inputs_.size()))), threshold_(p.get_float("threshold")), accuracy_(p.get_float("accuracy")),
        max_gradient_(p.get_float("max_gradient")), open_(p.get_bool("open")) {
    if (p.has("sphere_center") != p.has("sphere_radius"))
      p.fail(p.has("sphere_center") ? "sphere_center" : "sphere_radius",
             "a container sphere needs both sphere_center and sphere_radius");
    sphere_ = p.has("sphere_radius");
    if (sphere_) {
      center_ = p.get_vec3("sphere_center");
      radius_ = p.get_float("sphere_radius");
      box_ = {center_ - Vec3(radius_), center_ + Vec3(radius_)};
    } else {
      box_ = {p.get_vec3("bounds_min"), p.get_vec3("bounds_max")};
      if (!(box_.lo.x < box_.hi.x && box_.lo.y < box_.hi.y && box_.lo.z < box_.hi.z))
        p.fail("bounds_max", "must be greater than bounds_min on every axis");
    }
    const Vec3 size = box_.hi - box_.lo;
    normal_step_ = 1e-5 * std::max({size.x, size.y, size.z});
  }

  Bounds3 object_bounds() const override { return box_; }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    double t0, t1;
    if (!container(ray, t0, t1)) return false;
    const double from = std::max(t0, ray.tmin), to = std::min(t1, tmax);
    if (!(from < to)) return false;
    // The container's face where the ray enters it inside the solid.
    if (!open_ && t0 > ray.tmin && g(ray.at(t0)) < 0) {
      t = t0;
      uv = kClipBoxFace;
      return true;
    }
    if (first_root(ray, from, to, t)) {
      uv = Vec2(0.0);
      return true;
    }
    // Leaving the container from inside the solid: its face again.
    if (!open_ && t1 < tmax && g(ray.at(t1)) < 0) {
      t = t1;
      uv = kClipBoxFace;
      return true;
    }
    return false;
  }

  bool closed() const override { return !open_; }
  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override {
    double t0, t1;
    if (!container(ray, t0, t1)) return;
    std::vector<double> roots;
    double from = t0, root;
    while (from < t1 && first_root(ray, from, t1, root)) {
      roots.push_back(root);
      from = root + step_floor(ray);
    }
    clipped_solid_crossings(t0, t1, roots, [&](double t) { return g(ray.at(t)) < 0; }, out);
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2& uv) const override {
    if (uv == kClipBoxFace) return container_face(ray, t);
    LocalSurface s;
    s.p = ray.at(t);
    const double h = normal_step_;
    Vec3 grad;
    for (int a = 0; a < 3; ++a) {
      Vec3 e(0.0);
      e[a] = h;
      grad[a] = (g(s.p + e) - g(s.p - e)) / (2 * h);
    }
    s.n = glm::dot(grad, grad) > 0 ? grad : -ray.direction;
    // The root is known to within accuracy along the ray.
    s.p_error = double_gamma(4) * (glm::abs(ray.origin) + glm::abs(t * ray.direction)) + Vec3(accuracy_);
    orthonormal_basis(glm::normalize(s.n), s.dpdu, s.dpdv);
    return s;
  }

  std::string summary() const override {
    std::ostringstream s;
    s << "isosurface in a " << (sphere_ ? "sphere" : "box") << " (" << box_.lo.x << ", " << box_.lo.y << ", "
      << box_.lo.z << ") - (" << box_.hi.x << ", " << box_.hi.y << ", " << box_.hi.z << "), max_gradient "
      << max_gradient_;
    return s.str();
  }

 private:
  // The inputs are read at the point alone: a shape has no hit to give them yet.
  double g(const Vec3& p) const {
    const double v[3] = {p.x, p.y, p.z};
    static const Hit kNoHit{};
    const TextureInputs inputs(inputs_, kNoHit);
    return f_.evaluate(v, &inputs) - threshold_;
  }

  // The smallest step along the ray: accuracy in object units.
  double step_floor(const Ray& ray) const { return accuracy_ / glm::length(ray.direction); }

  // The first sign change of g in (from, to], bisected to accuracy.
  bool first_root(const Ray& ray, double from, double to, double& root) const {
    const double speed = max_gradient_ * glm::length(ray.direction), floor = step_floor(ray);
    double t = from, value = g(ray.at(t));
    for (int i = 0; i < kMaxSteps && t < to; ++i) {
      const double next = std::min(to, t + std::max(std::abs(value) / speed, floor));
      const double next_value = g(ray.at(next));
      if ((value < 0) != (next_value < 0)) {
        double lo = t, hi = next;
        const bool below = value < 0;
        while (hi - lo > floor) {
          const double mid = 0.5 * (lo + hi);
          ((g(ray.at(mid)) < 0) == below ? lo : hi) = mid;
        }
        root = 0.5 * (lo + hi);
        return true;
      }
      t = next;
      value = next_value;
    }
    return false;
  }

  bool container(const Ray& ray, double& t0, double& t1) const {
    if (!sphere_) return clip_to_box(ray, box_, t0, t1);
    const Vec3 oc = ray.origin - center_;
    const double a = glm::dot(ray.direction, ray.direction), b = glm::dot(oc, ray.direction);
    const double disc = b * b - a * (glm::dot(oc, oc) - radius_ * radius_);
    if (disc <= 0) return false;
    const double root = std::sqrt(disc);
    t0 = (-b - root) / a;
    t1 = (-b + root) / a;
    return true;
  }

  LocalSurface container_face(const Ray& ray, double t) const {
    if (!sphere_) return clip_box_face(box_, ray, t);
    LocalSurface s;
    s.p = ray.at(t);
    s.n = s.p - center_;
    s.p_error = double_gamma(4) * (glm::abs(ray.origin) + glm::abs(s.p));
    orthonormal_basis(glm::normalize(s.n), s.dpdu, s.dpdv);
    return s;
  }

  std::vector<std::shared_ptr<const Texture>> inputs_;
  Expression f_;
  double threshold_, accuracy_, max_gradient_;
  bool open_;
  bool sphere_ = false;
  Vec3 center_{0.0};
  double radius_ = 1;
  Bounds3 box_;
  double normal_step_ = 1e-5;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "isosurface",
             "The surface f(x, y, z) = threshold of an expression, inside where f < threshold, within a box or "
             "sphere (POV-Ray's isosurface).",
             {
                 {"expression", ParamType::String, Default::required(),
                  "f as an expression of x, y and z in object space (docs/expressions.md)"},
                 {"inputs", ParamType::Textures, Default::none(),
                  "Textures the expression reads with input(i, channel, x, y, z)", Range::non_negative()},
                 {"threshold", ParamType::Float, 0.0, "The value of f on the surface"},
                 {"max_gradient", ParamType::Float, 1.1,
                  "The most f changes per unit of length: the ray's step; too low a value misses thin parts",
                  Range::positive()},
                 {"accuracy", ParamType::Float, 0.001, "How closely the surface is found, in object units",
                  Range::positive()},
                 {"bounds_min", ParamType::Vec3, Default::vec(-1, -1, -1), "Container box, lower corner"},
                 {"bounds_max", ParamType::Vec3, Default::vec(1, 1, 1), "Container box, upper corner"},
                 {"sphere_center", ParamType::Vec3, Default::none(), "A container sphere's centre, in place of the box"},
                 {"sphere_radius", ParamType::Float, Default::none(), "A container sphere's radius", Range::positive()},
                 {"open", ParamType::Bool, false,
                  "Leave out the container's faces where the solid reaches them (POV-Ray's open)"},
             }},
      [](const Params& p) { return std::make_unique<Isosurface>(p); });
}
