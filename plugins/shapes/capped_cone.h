// A cone frustum between two points, its radius varying linearly from one end to the other (a
// cylinder when both radii agree): POV-Ray's cone and cylinder, with their end caps unless open.
// Shared by the cylinder and cone plugins (header only: plugins link against libglint alone).
#pragma once

#include "glint/contract/plugin.h"

#include <cstdio>

namespace glint {

class CappedCone final : public AnalyticShape {
 public:
  enum Face { kSide = 0, kBaseCap = 1, kEndCap = 2 };  // carried in uv.x from the hit to surface_object

  CappedCone(const Params& p, const Vec3& base, double base_radius, const Vec3& cap, double cap_radius,
             const char* what)
      : AnalyticShape(p.get_transform("transform")), base_(base), cap_(cap), r0_(base_radius), r1_(cap_radius),
        open_(p.get_bool("open")), what_(what) {
    height_ = glm::length(cap - base);
    if (!(height_ > 0)) p.fail("cap", "is the base point: the " + std::string(what) + " has no height");
    axis_ = (cap - base) / height_;
    orthonormal_basis(axis_, e1_, e2_);
    slope_ = (r1_ - r0_) / height_;
  }

  Bounds3 object_bounds() const override {
    // Each end is a disc: its extent along world axis i is r * sqrt(1 - axis_i^2).
    const Vec3 spread = glm::sqrt(glm::max(Vec3(1.0) - axis_ * axis_, Vec3(0.0)));
    Bounds3 b;
    b.extend(base_ - r0_ * spread);
    b.extend(base_ + r0_ * spread);
    b.extend(cap_ - r1_ * spread);
    b.extend(cap_ + r1_ * spread);
    return b;
  }

  bool closed() const override { return !open_; }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    if (!open_) {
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
    // Open: the roots of the side that lie between the two end planes.
    const Line l = line(ray);
    double roots[2];
    const int n = side_roots(l, roots);
    for (int i = 0; i < n; ++i) {
      const double s = l.s0 + roots[i] * l.sd;
      if (roots[i] > ray.tmin && roots[i] < tmax && s >= 0 && s <= height_) {
        t = roots[i];
        uv = Vec2(kSide, 0);
        return true;
      }
    }
    return false;
  }

  // The line is inside where it is inside the (double) cone and between the end planes; within
  // the planes the radius is never negative, so the second nappe never counts.
  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override {
    const Line l = line(ray);
    double side[2][2];  // up to two intervals inside the side's quadric
    const int n = side_intervals(l, side);
    double lo = -kInfinity, hi = kInfinity;
    Face lo_face = kSide, hi_face = kSide;
    if (l.sd == 0) {
      if (l.s0 < 0 || l.s0 > height_) return;
    } else {
      lo = -l.s0 / l.sd, hi = (height_ - l.s0) / l.sd;
      lo_face = kBaseCap, hi_face = kEndCap;
      if (lo > hi) std::swap(lo, hi), std::swap(lo_face, hi_face);
    }
    for (int i = 0; i < n; ++i) {
      const bool side_lo = side[i][0] > lo, side_hi = side[i][1] < hi;
      const double t0 = side_lo ? side[i][0] : lo, t1 = side_hi ? side[i][1] : hi;
      if (!(t0 <= t1)) continue;
      out.push_back({t0, true, Vec2(side_lo ? kSide : lo_face, 0), 0});
      out.push_back({t1, false, Vec2(side_hi ? kSide : hi_face, 0), 0});
    }
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2& uv) const override {
    LocalSurface s;
    const Vec3 q = ray.at(t) - base_;
    double along = glm::dot(q, axis_);
    const Vec3 radial = q - along * axis_;
    const double rho = glm::length(radial);
    const Vec3 out_dir = rho > 0 ? radial / rho : e1_;
    double phi = std::atan2(glm::dot(out_dir, e2_), glm::dot(out_dir, e1_));
    if (phi < 0) phi += 2 * kPi;
    const Vec3 around = glm::cross(axis_, out_dir);  // d(out_dir)/d(phi)
    const int face = int(uv.x);
    if (face == kSide) {
      along = std::clamp(along, 0.0, height_);
      const double r = r0_ + slope_ * along;
      s.p = base_ + along * axis_ + r * out_dir;  // back onto the surface
      s.n = out_dir - slope_ * axis_;
      s.uv = Vec2(phi / (2 * kPi), along / height_);
      s.dpdu = 2 * kPi * r * around;
      s.dpdv = height_ * axis_ + (r1_ - r0_) * out_dir;
      s.dndu = 2 * kPi * around;  // n turns with out_dir around the axis, not along it
    } else {
      const bool end = face == kEndCap;
      const double r = end ? r1_ : r0_;
      s.p = (end ? cap_ : base_) + radial;  // exactly in the cap's plane
      s.n = end ? axis_ : -axis_;
      s.uv = Vec2(phi / (2 * kPi), r > 0 ? rho / r : 0.0);
      s.dpdu = 2 * kPi * rho * around;
      s.dpdv = r * out_dir;
    }
    s.p_error = double_gamma(16) * (glm::abs(s.p) + glm::abs(base_) + glm::abs(cap_) + Vec3(r0_ + r1_));
    return s;
  }

  std::string summary() const override {
    char text[96];
    if (r0_ == r1_) std::snprintf(text, sizeof text, "%s radius %g height %g%s", what_, r0_, height_, open_ ? " (open)" : "");
    else std::snprintf(text, sizeof text, "%s radii %g to %g height %g%s", what_, r0_, r1_, height_, open_ ? " (open)" : "");
    return text;
  }

 private:
  // The ray in the cone's frame: radial parts and heights along the axis. The origin is moved to
  // the point of the line nearest the base first, so that a ray from far away does not cancel.
  struct Line {
    double shift;   // t of the new origin
    Vec3 ol, dl;    // radial parts of origin and direction
    double s0, sd;  // height of the origin, and its rate along the ray (in the original t)
  };

  Line line(const Ray& ray) const {
    Line l;
    const Vec3 o = ray.origin - base_, d = ray.direction;
    l.shift = -glm::dot(o, d) / glm::dot(d, d);
    const Vec3 near = o + l.shift * d;
    l.sd = glm::dot(d, axis_);
    l.dl = d - l.sd * axis_;
    const double s_near = glm::dot(near, axis_);
    l.ol = near - s_near * axis_;
    l.s0 = s_near - l.shift * l.sd;  // the height at t = 0
    return l;
  }

  // |ol + t' dl|^2 - (rho + k sd t')^2 = A t'^2 + 2 B t' + C, in t' = t - shift.
  void side_quadratic(const Line& l, double& A, double& B, double& C) const {
    const double rho = r0_ + slope_ * (l.s0 + l.shift * l.sd);
    A = glm::dot(l.dl, l.dl) - slope_ * slope_ * l.sd * l.sd;
    B = glm::dot(l.ol, l.dl) - slope_ * rho * l.sd;
    C = glm::dot(l.ol, l.ol) - rho * rho;
  }

  // The real roots of the side quadratic, ascending; returns how many.
  int side_roots(const Line& l, double roots[2]) const {
    double A, B, C;
    side_quadratic(l, A, B, C);
    if (A == 0) {
      if (B == 0) return 0;
      roots[0] = l.shift - C / (2 * B);
      return 1;
    }
    double disc = B * B - A * C;
    if (slope_ == 0) {  // a cylinder: A (r^2 - |ol - (B/A) dl|^2) keeps its precision (pbrt-v4 6.8.4)
      const Vec3 f = l.ol - (B / A) * l.dl;
      disc = A * (r0_ * r0_ - glm::dot(f, f));
    }
    if (!(disc >= 0)) return 0;
    const double q = -(B + std::copysign(std::sqrt(disc), B));
    double t0 = q / A, t1 = q != 0 ? C / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    roots[0] = l.shift + t0;
    roots[1] = l.shift + t1;
    return 2;
  }

  // Where the line is inside the side's quadric (negative): up to two intervals, possibly unbounded.
  int side_intervals(const Line& l, double out[2][2]) const {
    double A, B, C;
    side_quadratic(l, A, B, C);
    double r[2];
    const int n = side_roots(l, r);
    auto set = [&](int i, double a, double b) { out[i][0] = a, out[i][1] = b; };
    if (A > 0) {
      if (n < 2) return 0;
      set(0, r[0], r[1]);
      return 1;
    }
    if (A < 0) {  // a line steeper than the cone's side: inside outside the roots
      if (n < 2) {
        set(0, -kInfinity, kInfinity);
        return 1;
      }
      set(0, -kInfinity, r[0]);
      set(1, r[1], kInfinity);
      return 2;
    }
    if (B == 0) {  // along the axis of a cylinder, or parallel to a side line through the apex
      if (C > 0) return 0;
      set(0, -kInfinity, kInfinity);
      return 1;
    }
    if (B > 0) set(0, -kInfinity, r[0]);
    else set(0, r[0], kInfinity);
    return 1;
  }

  Vec3 base_, cap_;
  double r0_, r1_;
  bool open_;
  const char* what_;
  double height_ = 0, slope_ = 0;
  Vec3 axis_{0.0}, e1_{0.0}, e2_{0.0};
};

}  // namespace glint
