#include "glint/kits/geometry/triangle_mesh.h"

#include "glint/contract/build_context.h"
#include "glint/render/accel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include "glint/contract/differentials.h"

namespace glint {

TriangleMesh::TriangleMesh(const MeshData& data, const Transform& to_world, const Params& p, const char* source,
                           bool smooth, std::string label)
    : label_(std::move(label)) {
  positions_.reserve(data.positions.size() * 3 + 1);
  for (size_t i = 0; i < data.positions.size(); ++i) {
    const Vec3 w = to_world.point(data.positions[i]);
    if (!is_finite(w)) p.fail(source, "vertex " + std::to_string(i) + " is not finite (NaN or infinite)");
    if (max_component(glm::abs(w)) > kMaxCoordinate)
      p.fail(source, "vertex " + std::to_string(i) + " lands beyond the coordinates glint can trace (magnitude up to " +
                             kMaxCoordinateText + ")");
    for (int k = 0; k < 3; ++k) positions_.push_back(float(w[k]));
    bounds_.extend(Vec3(float(w.x), float(w.y), float(w.z)));
  }
  positions_.push_back(0.f);  // Embree may read one float past the last vertex
  for (const Vec3& n : data.normals) normals_.push_back(glm::length(n) > 0 ? glm::normalize(to_world.normal(n)) : n);
  uvs_ = data.uvs;
  if (smooth && normals_.empty()) normals_ = smooth_normals(data);
  size_t degenerate = 0;
  for (size_t t = 0; t + 2 < data.indices.size(); t += 3) {
    const uint32_t a = data.indices[t], b = data.indices[t + 1], c = data.indices[t + 2];
    if (a >= data.positions.size() || b >= data.positions.size() || c >= data.positions.size())
      p.fail(source, "triangle " + std::to_string(t / 3) + " has an index out of range");
    if (glm::length(glm::cross(vertex(b) - vertex(a), vertex(c) - vertex(a))) == 0) {
      ++degenerate;  // zero area or repeated indices: nothing to hit, and no normal
      continue;
    }
    indices_.insert(indices_.end(), {a, b, c});
  }
  if (degenerate && p.context())
    p.context()->warn(p.location(source), "skipped " + std::to_string(degenerate) + " degenerate triangles");
  if (indices_.empty()) p.fail(source, "the mesh has no triangle with a non-zero area");
}

std::vector<Vec3> TriangleMesh::smooth_normals(const MeshData& data) const {
  std::vector<Vec3> n(data.positions.size(), Vec3(0.0));
  for (size_t t = 0; t + 2 < data.indices.size(); t += 3) {
    const uint32_t a = data.indices[t], b = data.indices[t + 1], c = data.indices[t + 2];
    const Vec3 face = glm::cross(vertex(b) - vertex(a), vertex(c) - vertex(a));  // area-weighted
    n[a] += face, n[b] += face, n[c] += face;
  }
  for (Vec3& v : n)
    if (glm::dot(v, v) > 0) v = glm::normalize(v);
  return n;
}

Json TriangleMesh::geometry_json() const {
  Json out = {{"positions", std::vector<float>(positions_.begin(), positions_.end() - 1)}, {"indices", indices_}};
  if (!normals_.empty()) {
    Json normals = Json::array();
    for (const Vec3& n : normals_) normals.insert(normals.end(), {n.x, n.y, n.z});
    out["normals"] = normals;
  }
  return out;
}

void TriangleMesh::build(Accel& accel) {
  if (indices_.empty()) return;
  if (step_positions_.empty())
    accel.add_triangles(positions_, positions_.size() / 3, indices_, this);
  else
    accel.add_moving_triangles(step_positions_, positions_.size() / 3, indices_, this);
}

void TriangleMesh::set_motion(const Transform& start, const Transform& end) {
  const TransformMotion motion(start, end);
  // Embree moves vertices on straight lines between time steps: enough steps that a turning mesh
  // keeps its shape (a chord of 5 degrees is 0.1% short of its arc).
  const int steps = motion.rotates() ? std::clamp(1 + int(std::ceil(motion.rotation_angle() / radians(5.0))), 2, 129) : 2;
  const Transform to_start = start.inverse();
  const size_t count = positions_.size() / 3;
  step_positions_.assign(size_t(steps), {});
  step_normals_.assign(size_t(steps), {});
  for (int k = 0; k < steps; ++k) {
    // The vertices were placed at shutter open; take them back to the object frame and out again.
    const Transform move = motion.at(double(k) / (steps - 1)) * to_start;
    std::vector<float>& out = step_positions_[size_t(k)];
    out.reserve(3 * count + 1);
    for (size_t i = 0; i < count; ++i) {
      const Vec3 w = move.point(vertex(uint32_t(i)));
      if (!is_finite(w) || max_component(glm::abs(w)) > kMaxCoordinate)
        throw std::invalid_argument("transform_end takes a vertex beyond the coordinates glint can trace");
      for (int c = 0; c < 3; ++c) out.push_back(float(w[c]));
      bounds_.extend(Vec3(out[3 * i], out[3 * i + 1], out[3 * i + 2]));
    }
    out.push_back(0.f);  // Embree may read one float past the last vertex
    for (const Vec3& n : normals_)
      step_normals_[size_t(k)].push_back(glm::length(n) > 0 ? glm::normalize(move.normal(n)) : n);
  }
}

int TriangleMesh::moving_segment_at(double time) const {
  if (step_positions_.empty()) return -1;
  const int segments = int(step_positions_.size()) - 1;
  return std::clamp(int(std::floor(time * segments)), 0, segments - 1);
}

Vec3 TriangleMesh::vertex(uint32_t i, int segment, double f) const {
  if (segment < 0) return vertex(i);
  // As Embree interpolates: linearly between the two time steps around the ray's time.
  const float* a = &step_positions_[size_t(segment)][3 * i];
  const float* b = &step_positions_[size_t(segment) + 1][3 * i];
  return (1 - f) * Vec3(a[0], a[1], a[2]) + f * Vec3(b[0], b[1], b[2]);
}

Vec3 TriangleMesh::normal(uint32_t i, int segment, double f) const {
  if (segment < 0) return normals_[i];
  return (1 - f) * step_normals_[size_t(segment)][i] + f * step_normals_[size_t(segment) + 1][i];
}

void TriangleMesh::fill_hit(const Ray& ray, const RawHit& raw, Hit& hit) const {
  const uint32_t* tri = &indices_[size_t(raw.primitive) * 3];
  const int moving_segment = moving_segment_at(ray.time);
  const double f = moving_segment < 0 ? 0.0
                                      : std::clamp(ray.time * double(step_positions_.size() - 1) - moving_segment, 0.0, 1.0);
  const Vec3 v0 = vertex(tri[0], moving_segment, f), v1 = vertex(tri[1], moving_segment, f),
             v2 = vertex(tri[2], moving_segment, f);
  Vec3 vn[3];
  if (!normals_.empty())
    for (int k = 0; k < 3; ++k) vn[k] = normal(tri[k], moving_segment, f);
  // Embree found the triangle in float; solve the hit again in double (Moller-Trumbore), so a
  // point near an edge or a texture boundary is placed as exactly as an analytic shape's.
  double t = raw.t, b1 = raw.uv.x, b2 = raw.uv.y;
  const Vec3 e1 = v1 - v0, e2 = v2 - v0, pv = glm::cross(ray.direction, e2);
  if (const double det = glm::dot(e1, pv); det != 0) {
    const Vec3 tv = ray.origin - v0, qv = glm::cross(tv, e1);
    const double u = glm::dot(tv, pv) / det, v = glm::dot(ray.direction, qv) / det;
    if (u >= 0 && v >= 0 && u + v <= 1) t = glm::dot(e2, qv) / det, b1 = u, b2 = v;
  }
  const double b0 = 1.0 - b1 - b2;
  hit.t = t;
  hit.p = b0 * v0 + b1 * v1 + b2 * v2;
  hit.p_object = hit.p;
  // Embree intersects in float, with errors relative to the largest coordinate in play (a
  // plane's exact y = 0 says nothing about its float test), and the next ray's origin is
  // rounded to float: bound both, alike on every axis.
  const double magnitude = std::max({max_component(glm::abs(v0)), max_component(glm::abs(v1)),
                                     max_component(glm::abs(v2)), max_component(glm::abs(hit.p))});
  hit.p_error = Vec3(float_gamma(8) * magnitude);
  hit.ng = glm::normalize(glm::cross(v1 - v0, v2 - v0));
  hit.ns = hit.ng;
  if (!normals_.empty()) {
    const Vec3 n = b0 * vn[0] + b1 * vn[1] + b2 * vn[2];
    if (glm::dot(n, n) > 0) hit.ns = glm::normalize(n);
    if (glm::dot(hit.ns, hit.ng) < 0) hit.ng = -hit.ng;  // the normals say which side is out
  }
  Vec2 t0(0, 0), t1(1, 0), t2(0, 1);
  if (!uvs_.empty()) t0 = uvs_[tri[0]], t1 = uvs_[tri[1]], t2 = uvs_[tri[2]];
  hit.uv = b0 * t0 + b1 * t1 + b2 * t2;
  const Vec2 duv02 = t0 - t2, duv12 = t1 - t2;
  const Vec3 dp02 = v0 - v2, dp12 = v1 - v2;
  const double det = duv02.x * duv12.y - duv02.y * duv12.x;
  if (std::abs(det) > 1e-12) {
    hit.dpdu = (duv12.y * dp02 - duv02.y * dp12) / det;
    hit.dpdv = (duv02.x * dp12 - duv12.x * dp02) / det;
  } else {
    orthonormal_basis(hit.ng, hit.dpdu, hit.dpdv);
  }
  hit.dpdu_object = hit.dpdu;  // a mesh's object frame is the world (p_object = p)
  hit.dpdv_object = hit.dpdv;
  if (!normals_.empty()) {
    // How the interpolated normal turns along dp/du and dp/dv: each tangent in barycentric
    // steps (db1, db2) along the edges e1, e2, then the same steps across the vertex normals.
    const Vec3 n = b0 * vn[0] + b1 * vn[1] + b2 * vn[2];
    const Vec3 dn1 = vn[1] - vn[0], dn2 = vn[2] - vn[0];
    const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2), gram = g11 * g22 - g12 * g12;
    const auto dn = [&](const Vec3& w) {
      if (!(gram > 0)) return Vec3(0.0);
      const double r1 = glm::dot(e1, w), r2 = glm::dot(e2, w);
      const double db1 = (g22 * r1 - g12 * r2) / gram, db2 = (g11 * r2 - g12 * r1) / gram;
      return unit_vector_derivative(n, db1 * dn1 + db2 * dn2);
    };
    hit.dndu = dn(hit.dpdu);
    hit.dndv = dn(hit.dpdv);
  } else {
    hit.dndu = hit.dndv = Vec3(0.0);
  }
}

bool TriangleMesh::prepare_surface_sampling() {
  std::vector<double> areas(triangle_count());
  area_ = 0;
  for (size_t i = 0; i < areas.size(); ++i) {
    const uint32_t* tri = &indices_[3 * i];
    areas[i] = 0.5 * glm::length(glm::cross(vertex(tri[1]) - vertex(tri[0]), vertex(tri[2]) - vertex(tri[0])));
    area_ += areas[i];
  }
  if (!(area_ > 0) || !std::isfinite(area_)) return false;
  triangle_by_area_ = Distribution1D(std::move(areas));
  return true;
}

// A triangle in proportion to its area by u.x, whose place within the triangle's bin is uniform
// again and, with u.y, picks a point uniform in the triangle (pbrt-v4's SampleUniformTriangle by
// square root). The hit is then filled as a ray along the normal would fill it.
void TriangleMesh::sample_surface(const Vec2& u, Hit& hit) const {
  int bin = 0;
  const double x = triangle_by_area_.sample(u.x, nullptr, &bin);
  const double u0 = std::clamp(x * triangle_by_area_.size() - bin, 0.0, 1.0), r = std::sqrt(u0);
  const double b1 = r * (1.0 - u.y), b2 = r * u.y;
  const uint32_t* tri = &indices_[size_t(bin) * 3];
  const Vec3 v0 = vertex(tri[0]), v1 = vertex(tri[1]), v2 = vertex(tri[2]);
  const Vec3 q = (1.0 - b1 - b2) * v0 + b1 * v1 + b2 * v2;
  const Vec3 n = glm::normalize(glm::cross(v1 - v0, v2 - v0));
  Ray ray;
  ray.origin = q + n;
  ray.direction = -n;
  RawHit raw;
  raw.primitive = unsigned(bin);
  raw.t = 1;
  raw.uv = Vec2(b1, b2);
  fill_hit(ray, raw, hit);
  hit.shape = this;
  hit.material = material();
}

std::string TriangleMesh::summary() const {
  return label_ + ", " + std::to_string(triangle_count()) + " triangles, " + std::to_string(positions_.size() / 3) +
         " vertices";
}

}  // namespace glint
