// A triangle mesh from a glTF 2.0 file or inline arrays, handed to Embree as native triangles.
// Hit points are rebuilt in double from the barycentrics; the error bound covers Embree's float
// arithmetic, so rays leaving the surface cannot hit it again.
#include "glint/builder.h"
#include "glint/mesh_data.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class Mesh final : public Shape {
 public:
  explicit Mesh(const Params& p) {
    MeshData data;
    if (p.has("file") == p.has("positions"))
      p.fail(p.has("file") ? "positions" : "file", "give either \"file\" (glTF) or inline \"positions\" and \"indices\"");
    if (p.has("file")) {
      try {
        data = load_gltf_meshes(p.get_path("file"));
      } catch (const std::exception& e) {
        p.fail("file", e.what());
      }
    } else {
      data = inline_data(p);
    }
    const Transform to_world = p.get_transform("transform");
    build_from(data, to_world, p);
  }

  void build(Accel& accel) override {
    if (!indices_.empty()) accel.add_triangles(positions_, positions_.size() / 3, indices_, this);
  }

  void fill_hit(const Ray& ray, const RawHit& raw, Hit& hit) const override {
    const uint32_t* tri = &indices_[size_t(raw.primitive) * 3];
    const Vec3 v0 = vertex(tri[0]), v1 = vertex(tri[1]), v2 = vertex(tri[2]);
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
      const Vec3 n = b0 * normals_[tri[0]] + b1 * normals_[tri[1]] + b2 * normals_[tri[2]];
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
  }

  Bounds3 bounds() const override { return bounds_; }
  size_t triangle_count() const override { return indices_.size() / 3; }
  std::string summary() const override {
    return "mesh, " + std::to_string(triangle_count()) + " triangles, " + std::to_string(positions_.size() / 3) +
           " vertices";
  }

 private:
  Vec3 vertex(uint32_t i) const { return Vec3(positions_[3 * i], positions_[3 * i + 1], positions_[3 * i + 2]); }

  static MeshData inline_data(const Params& p) {
    MeshData m;
    const auto pos = p.get_floats("positions");
    if (pos.size() % 3) p.fail("positions", "must hold x, y, z per vertex (" + std::to_string(pos.size()) + " numbers)");
    for (size_t i = 0; i < pos.size(); i += 3) m.positions.emplace_back(pos[i], pos[i + 1], pos[i + 2]);
    if (!p.has("indices")) p.fail("positions", "inline meshes need \"indices\" too");
    for (int64_t i : p.get_ints("indices")) {
      if (i < 0 || size_t(i) >= m.positions.size())
        p.fail("indices", "index " + std::to_string(i) + " is out of range (the mesh has " +
                              std::to_string(m.positions.size()) + " vertices)");
      m.indices.push_back(uint32_t(i));
    }
    if (m.indices.size() % 3) p.fail("indices", "must hold three indices per triangle");
    if (p.has("normals")) {
      const auto n = p.get_floats("normals");
      if (n.size() != pos.size()) p.fail("normals", "must hold one normal per vertex");
      for (size_t i = 0; i < n.size(); i += 3) m.normals.emplace_back(n[i], n[i + 1], n[i + 2]);
    }
    if (p.has("uvs")) {
      const auto t = p.get_floats("uvs");
      if (t.size() != pos.size() / 3 * 2) p.fail("uvs", "must hold one u, v pair per vertex");
      for (size_t i = 0; i < t.size(); i += 2) m.uvs.emplace_back(t[i], t[i + 1]);
    }
    return m;
  }

  void build_from(const MeshData& data, const Transform& to_world, const Params& p) {
    const char* source = p.has("file") ? "file" : "positions";
    positions_.reserve(data.positions.size() * 3 + 1);
    for (size_t i = 0; i < data.positions.size(); ++i) {
      const Vec3 w = to_world.point(data.positions[i]);
      if (!is_finite(w)) p.fail(source, "vertex " + std::to_string(i) + " is not finite (NaN or infinite)");
      if (max_component(glm::abs(w)) > kMaxCoordinate)
        p.fail(source, "vertex " + std::to_string(i) + " lands beyond the coordinates glint can trace (magnitude up to 1e30)");
      for (int k = 0; k < 3; ++k) positions_.push_back(float(w[k]));
      bounds_.extend(Vec3(float(w.x), float(w.y), float(w.z)));
    }
    positions_.push_back(0.f);  // Embree may read one float past the last vertex
    for (const Vec3& n : data.normals) normals_.push_back(glm::length(n) > 0 ? glm::normalize(to_world.normal(n)) : n);
    uvs_ = data.uvs;
    if (p.get_bool("smooth") && normals_.empty()) normals_ = smooth_normals(data);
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

  std::vector<Vec3> smooth_normals(const MeshData& data) const {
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

  std::vector<float> positions_;  // world space, float: what Embree intersects
  std::vector<uint32_t> indices_;
  std::vector<Vec3> normals_;
  std::vector<Vec2> uvs_;
  Bounds3 bounds_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "mesh", "A triangle mesh from a glTF 2.0 file (.gltf/.glb) or inline arrays.",
             {
                 {"file", ParamType::Path, Default::none(), "glTF 2.0 file; every mesh of its default scene"},
                 {"positions", ParamType::Floats, Default::none(), "Inline vertex positions, x y z per vertex"},
                 {"indices", ParamType::Ints, Default::none(), "Inline triangle indices, three per triangle",
                  Range::non_negative()},
                 {"normals", ParamType::Floats, Default::none(), "Inline vertex normals for smooth shading"},
                 {"uvs", ParamType::Floats, Default::none(), "Inline texture coordinates, u v per vertex"},
                 {"smooth", ParamType::Bool, false, "Compute smooth vertex normals when the mesh has none"},
             }},
      [](const Params& p) { return std::make_unique<Mesh>(p); });
}
