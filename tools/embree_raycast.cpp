// glint_embree_raycast: the raw-Embree peer of glint's mesh benchmark. It reads the same scene
// (a glint JSON scene holding one glTF mesh, a pinhole camera and a point light), builds the same
// Embree scene (RTC_SCENE_FLAG_ROBUST, RTC_BUILD_QUALITY_HIGH, native triangles from shared
// float buffers) and casts the rays glint's Whitted integrator casts with max_depth 1 and a
// non-reflecting material: one primary ray through each pixel centre, and for each hit that
// faces the light one shadow ray towards it, over 16x16 tiles in a oneTBB parallel_for, like
// src/glint/render/render.cpp. Nothing is shaded: what it measures is Embree's ray rate, the ceiling
// glint's render phase is compared with. It links Embree, oneTBB and tinygltf only (not libglint,
// whose start-up loads OpenImageIO and its few hundred libraries).
//
//   glint_embree_raycast SCENE.json [--resolution WxH] [--threads N] [--no-cull] [--output FILE.pgm]
//
// A human summary goes to stderr; one JSON object with the counts and times goes to stdout.
#include <embree3/rtcore.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <pmmintrin.h>
#include <sys/resource.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tiny_gltf.h>
#include <xmmintrin.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// Self-contained on purpose: no libglint, so neither its code nor the libraries it loads at start-up
// (OpenImageIO and its dependencies) are in this process. Shading maths in double, as glint's.
using Vec3 = glm::dvec3;
using Mat4 = glm::dmat4;
using Clock = std::chrono::steady_clock;
constexpr int kTileSize = 16;  // as glint (src/glint/render/render.h)
constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
double max_component(const Vec3& v) { return std::max({v.x, v.y, v.z}); }
constexpr double float_gamma(int n) {  // src/glint/math/math.h
  constexpr double eps = 0.5 * std::numeric_limits<float>::epsilon();
  return n * eps / (1 - n * eps);
}


double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "glint_embree_raycast: %s\n"
               "usage: glint_embree_raycast SCENE.json [--resolution WxH] [--threads N] [--no-cull] "
               "[--output FILE.pgm]\n",
               why.c_str());
  std::exit(1);
}

Vec3 vec3(const nlohmann::json& j, const char* what) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error(std::string(what) + " must be [x, y, z]");
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

// The camera of plugins/cameras/camera_frame.h: right-handed look-at, vertical fov, aspect W/H.
struct Camera {
  Vec3 position, forward, right, up;
  Camera(const nlohmann::json& c, int width, int height) {
    if (c.value("type", std::string("pinhole")) != "pinhole") throw std::runtime_error("the camera must be pinhole");
    position = c.contains("position") ? vec3(c["position"], "camera.position") : Vec3(0, 0, 5);
    const Vec3 target = c.contains("look_at") ? vec3(c["look_at"], "camera.look_at") : Vec3(0.0);
    const Vec3 up_hint = c.contains("up") ? vec3(c["up"], "camera.up") : Vec3(0, 1, 0);
    const double fov = c.value("fov", 45.0);
    forward = glm::normalize(target - position);
    const Vec3 side = glm::cross(forward, up_hint);
    const double height_at_1 = 2.0 * std::tan(fov * kPi / 180.0 / 2);
    right = glm::normalize(side) * height_at_1 * (double(width) / double(height));
    up = glm::normalize(glm::cross(side, forward)) * height_at_1;
  }
  Vec3 direction(double fx, double fy) const { return forward + (fx - 0.5) * right + (0.5 - fy) * up; }
};

// src/glint/contract/ray.cpp's offset_ray_origin.
Vec3 offset_ray_origin(const Vec3& p, const Vec3& p_error, const Vec3& ng, const Vec3& d) {
  const double distance = glm::dot(glm::abs(ng), p_error);
  Vec3 offset = distance * ng;
  if (glm::dot(d, ng) < 0) offset = -offset;
  Vec3 o = p + offset;
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > 0) o[i] = std::nextafter(o[i], kInfinity);
    else if (offset[i] < 0) o[i] = std::nextafter(o[i], -kInfinity);
  }
  return o;
}

// What glint::load_gltf_meshes (src/glint/kits/geometry/mesh_data.cpp) reads: every triangle primitive of every
// mesh in the default scene, placed by the node transforms; positions, normals, indices.
struct MeshData {
  std::vector<Vec3> positions, normals;
  std::vector<uint32_t> indices;
};

class GltfReader {
 public:
  explicit GltfReader(const std::filesystem::path& path) : file_(path.string()) {
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    const bool ok = path.extension() == ".glb" ? loader.LoadBinaryFromFile(&model_, &err, &warn, file_)
                                               : loader.LoadASCIIFromFile(&model_, &err, &warn, file_);
    if (!ok) fail("cannot read glTF: " + (err.empty() ? std::string("unknown error") : err));
  }

  MeshData read() const {
    MeshData out;
    if (!model_.scenes.empty()) {
      const int s = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      for (int n : model_.scenes.at(size_t(s)).nodes) visit(n, Mat4(1.0), out, 0);
    } else {
      for (const auto& mesh : model_.meshes)
        for (const auto& prim : mesh.primitives) append(prim, Mat4(1.0), out);
    }
    if (out.indices.empty()) fail("holds no triangles");
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(file_ + ": " + what); }

  std::vector<double> accessor(int index, int components) const {
    if (index < 0 || size_t(index) >= model_.accessors.size()) fail("bad accessor");
    const auto& acc = model_.accessors[index];
    if (acc.bufferView < 0 || size_t(acc.bufferView) >= model_.bufferViews.size()) fail("accessor without view");
    const auto& view = model_.bufferViews[acc.bufferView];
    const auto& buffer = model_.buffers.at(size_t(view.buffer));
    const int n = tinygltf::GetNumComponentsInType(acc.type);
    const int size = tinygltf::GetComponentSizeInBytes(acc.componentType);
    if (n != components || size <= 0) fail("accessor of the wrong type");
    const size_t stride = view.byteStride ? view.byteStride : size_t(n) * size;
    const size_t start = view.byteOffset + acc.byteOffset;
    if (acc.count > 0 && start + (acc.count - 1) * stride + size_t(n) * size > buffer.data.size())
      fail("accessor reads past its buffer");
    std::vector<double> out(acc.count * n);
    for (size_t i = 0; i < acc.count; ++i)
      for (int c = 0; c < n; ++c) {
        const unsigned char* p = buffer.data.data() + start + i * stride + size_t(c) * size;
        switch (acc.componentType) {
          case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); out[i * n + c] = f; break; }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p, 4); out[i * n + c] = u; break; }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t u; std::memcpy(&u, p, 2); out[i * n + c] = u; break; }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[i * n + c] = *p; break;
          default: fail("unsupported component type");
        }
      }
    return out;
  }

  void append(const tinygltf::Primitive& prim, const Mat4& m, MeshData& out) const {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) return;
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) fail("a primitive has no POSITION");
    const auto base = uint32_t(out.positions.size());
    const auto p = accessor(pos->second, 3);
    for (size_t i = 0; i < p.size(); i += 3) out.positions.push_back(Vec3(m * glm::dvec4(p[i], p[i + 1], p[i + 2], 1.0)));
    const glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(m)));
    if (const auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
      out.normals.resize(base, Vec3(0.0));
      const auto n = accessor(it->second, 3);
      for (size_t i = 0; i < n.size(); i += 3) {
        const Vec3 v = nm * Vec3(n[i], n[i + 1], n[i + 2]);
        out.normals.push_back(glm::length(v) > 0 ? glm::normalize(v) : v);
      }
    }
    if (!out.normals.empty()) out.normals.resize(out.positions.size(), Vec3(0.0));
    if (prim.indices >= 0) {
      for (double i : accessor(prim.indices, 1)) out.indices.push_back(base + uint32_t(i));
    } else {
      for (uint32_t i = 0; i < p.size() / 3; ++i) out.indices.push_back(base + i);
    }
    if (out.indices.size() % 3) fail("a triangle primitive's index count is not a multiple of 3");
  }

  Mat4 node_transform(const tinygltf::Node& node) const {
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
    Mat4 m(1.0);
    if (node.translation.size() == 3) m = glm::translate(m, Vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
      m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    if (node.scale.size() == 3) m = glm::scale(m, Vec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
  }

  void visit(int index, const Mat4& parent, MeshData& out, int depth) const {
    if (index < 0 || size_t(index) >= model_.nodes.size() || depth > 256) fail("bad node hierarchy");
    const auto& node = model_.nodes[index];
    const Mat4 m = parent * node_transform(node);
    if (node.mesh >= 0)
      for (const auto& prim : model_.meshes.at(size_t(node.mesh)).primitives) append(prim, m, out);
    for (int child : node.children) visit(child, m, out, depth + 1);
  }

  std::string file_;
  tinygltf::Model model_;
};

struct Counts {
  uint64_t primary = 0, hits = 0, shadow = 0, occluded = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const auto t_start = Clock::now();
  std::string scene_path, output;
  std::optional<std::pair<int, int>> resolution;
  int threads = 0;
  bool cull = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--resolution") {
      const std::string v = next();
      int w = 0, h = 0;
      if (std::sscanf(v.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1) usage("--resolution takes WxH");
      resolution = {w, h};
    } else if (a == "--threads") {
      threads = std::atoi(next().c_str());
      if (threads < 1) usage("--threads takes a positive integer");
    } else if (a == "--no-cull") {
      cull = false;
    } else if (a == "--output" || a == "-o") {
      output = next();
    } else if (a == "--help" || a == "-h") {
      usage("help");
    } else if (!a.empty() && a[0] == '-') {
      usage("unknown option " + a);
    } else if (scene_path.empty()) {
      scene_path = a;
    } else {
      usage("one scene file only");
    }
  }
  if (scene_path.empty()) usage("needs a scene file");

  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));

  try {
    // The scene: film size, camera, the first point light, the one mesh.
    std::ifstream in(scene_path);
    if (!in) throw std::runtime_error("cannot open " + scene_path);
    const nlohmann::json doc = nlohmann::json::parse(in, nullptr, true, /*ignore_comments=*/true);
    const auto film = doc.value("film", nlohmann::json::object());
    const int width = resolution ? resolution->first : film.value("width", 640);
    const int height = resolution ? resolution->second : film.value("height", 480);
    const Camera camera(doc.at("camera"), width, height);
    std::optional<Vec3> light;
    for (const auto& l : doc.value("lights", nlohmann::json::array()))
      if (l.value("type", std::string()) == "point") {
        light = vec3(l.at("position"), "light.position");
        break;
      }
    if (!light) throw std::runtime_error("the scene has no point light");
    std::string mesh_file;
    for (const auto& s : doc.value("shapes", nlohmann::json::array())) {
      if (s.value("type", std::string()) != "mesh" || !s.contains("file")) continue;
      if (!mesh_file.empty()) throw std::runtime_error("the scene holds more than one mesh file");
      if (s.contains("transform")) throw std::runtime_error("mesh transforms are not supported here");
      mesh_file = s["file"].get<std::string>();
    }
    if (mesh_file.empty()) throw std::runtime_error("the scene has no {\"type\": \"mesh\", \"file\": ...} shape");
    std::filesystem::path mesh_path(mesh_file);
    if (mesh_path.is_relative()) mesh_path = std::filesystem::path(scene_path).parent_path() / mesh_path;

    // The mesh, laid out as plugins/shapes/mesh.cpp does: world-space float positions plus one
    // float of padding, degenerate triangles dropped, unit normals.
    const MeshData data = GltfReader(mesh_path).read();
    std::vector<float> positions;
    positions.reserve(data.positions.size() * 3 + 1);
    for (const Vec3& p : data.positions)
      for (int k = 0; k < 3; ++k) positions.push_back(float(p[k]));
    positions.push_back(0.f);
    auto vertex = [&](uint32_t i) { return Vec3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]); };
    std::vector<Vec3> normals;
    normals.reserve(data.normals.size());
    for (const Vec3& n : data.normals) normals.push_back(glm::length(n) > 0 ? glm::normalize(n) : n);  // as mesh.cpp
    std::vector<uint32_t> indices;
    indices.reserve(data.indices.size());
    for (size_t t = 0; t + 2 < data.indices.size(); t += 3) {
      const uint32_t a = data.indices[t], b = data.indices[t + 1], c = data.indices[t + 2];
      if (glm::length(glm::cross(vertex(b) - vertex(a), vertex(c) - vertex(a))) == 0) continue;
      indices.insert(indices.end(), {a, b, c});
    }
    const auto t_loaded = Clock::now();

    RTCDevice device = rtcNewDevice("");
    if (!device) throw std::runtime_error("cannot create the Embree device");
    RTCScene scene = rtcNewScene(device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    const size_t vertex_count = data.positions.size();
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, positions.data(), 0,
                               3 * sizeof(float), vertex_count);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices.data(), 0,
                               3 * sizeof(uint32_t), indices.size() / 3);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene);
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE) throw std::runtime_error("Embree reported an error");
    const auto t_built = Clock::now();

    // The rays.
    const int tiles_x = (width + kTileSize - 1) / kTileSize, tiles_y = (height + kTileSize - 1) / kTileSize;
    const int tile_count = tiles_x * tiles_y;
    std::vector<unsigned char> image(size_t(width) * height, 0);
    tbb::combinable<Counts> counts;
    const Vec3 L = *light;
    const float inf = std::numeric_limits<float>::infinity();
    const auto t_cast0 = Clock::now();
    tbb::parallel_for(tbb::blocked_range<int>(0, tile_count, 1), [&](const tbb::blocked_range<int>& range) {
      _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);  // glint::enable_fast_float_mode
      _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
      Counts& c = counts.local();
      for (int tile = range.begin(); tile != range.end(); ++tile) {
        const int x0 = (tile % tiles_x) * kTileSize, y0 = (tile / tiles_x) * kTileSize;
        for (int y = y0; y < std::min(y0 + kTileSize, height); ++y)
          for (int x = x0; x < std::min(x0 + kTileSize, width); ++x) {
            const Vec3 d = glm::normalize(camera.direction((x + 0.5) / width, (y + 0.5) / height));
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            RTCRayHit rh;
            rh.ray.org_x = float(camera.position.x);
            rh.ray.org_y = float(camera.position.y);
            rh.ray.org_z = float(camera.position.z);
            rh.ray.dir_x = float(d.x);
            rh.ray.dir_y = float(d.y);
            rh.ray.dir_z = float(d.z);
            rh.ray.tnear = 0.f;
            rh.ray.tfar = inf;
            rh.ray.time = 0.f;
            rh.ray.mask = ~0u;
            rh.ray.id = 0;
            rh.ray.flags = 0;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(scene, &ctx, &rh);
            ++c.primary;
            unsigned char value = 0;
            if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
              ++c.hits;
              value = 40;
              // The hit as glint rebuilds it (plugins/shapes/mesh.cpp fill_hit), and the Whitted
              // integrator's test for a light in front of the surface.
              const uint32_t* tri = &indices[size_t(rh.hit.primID) * 3];
              const Vec3 v0 = vertex(tri[0]), v1 = vertex(tri[1]), v2 = vertex(tri[2]);
              // mesh.cpp solves the hit again in double (Moller-Trumbore) from the double ray.
              const Vec3 o0 = camera.position;
              double b1 = rh.hit.u, b2 = rh.hit.v;
              const Vec3 e1 = v1 - v0, e2 = v2 - v0, pv = glm::cross(d, e2);
              if (const double det = glm::dot(e1, pv); det != 0) {
                const Vec3 tv = o0 - v0, qv = glm::cross(tv, e1);
                const double u = glm::dot(tv, pv) / det, v = glm::dot(d, qv) / det;
                if (u >= 0 && v >= 0 && u + v <= 1) b1 = u, b2 = v;
              }
              const double b0 = 1.0 - b1 - b2;
              const Vec3 p = b0 * v0 + b1 * v1 + b2 * v2;
              const double magnitude = std::max({max_component(glm::abs(v0)), max_component(glm::abs(v1)),
                                                 max_component(glm::abs(v2)), max_component(glm::abs(p))});
              const Vec3 p_error(float_gamma(8) * magnitude);
              Vec3 ng = glm::normalize(glm::cross(v1 - v0, v2 - v0));
              Vec3 ns = ng;
              if (!normals.empty()) {
                const Vec3 n = b0 * normals[tri[0]] + b1 * normals[tri[1]] + b2 * normals[tri[2]];
                if (glm::dot(n, n) > 0) ns = glm::normalize(n);
                if (glm::dot(ns, ng) < 0) ng = -ng;
              }
              const bool front_face = glm::dot(d, ng) < 0;
              const Vec3 facing = front_face ? ns : -ns;
              const Vec3 wi = glm::normalize(L - p);
              const Vec3 wo = -d;
              const Vec3 n_eval = glm::dot(ns, wo) < 0 ? -ns : ns;
              if (!cull || (glm::dot(facing, wi) >= 1e-10 && glm::dot(n_eval, wi) >= 1e-10)) {
                const Vec3 o = offset_ray_origin(p, p_error, ng, L - p);
                const Vec3 sd = L - o;
                RTCRay r;
                r.org_x = float(o.x);
                r.org_y = float(o.y);
                r.org_z = float(o.z);
                r.dir_x = float(sd.x);
                r.dir_y = float(sd.y);
                r.dir_z = float(sd.z);
                r.tnear = 0.f;
                r.tfar = float(1.0 - 1e-7);
                r.time = 0.f;
                r.mask = ~0u;
                r.id = 0;
                r.flags = 0;
                RTCIntersectContext sctx;
                rtcInitIntersectContext(&sctx);
                rtcOccluded1(scene, &sctx, &r);
                ++c.shadow;
                if (r.tfar == -inf) ++c.occluded;
                else value = 255;
              }
            }
            image[size_t(y) * width + x] = value;
          }
      }
    });
    const auto t_cast1 = Clock::now();
    Counts total;
    counts.combine_each([&](const Counts& c) {
      total.primary += c.primary;
      total.hits += c.hits;
      total.shadow += c.shadow;
      total.occluded += c.occluded;
    });
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);

    if (!output.empty()) {
      std::ofstream out(output, std::ios::binary);
      out << "P5\n" << width << " " << height << "\n255\n";
      out.write(reinterpret_cast<const char*>(image.data()), std::streamsize(image.size()));
      if (!out) throw std::runtime_error("cannot write " + output);
    }

    rusage usage_self{};
    getrusage(RUSAGE_SELF, &usage_self);
    const auto t_end = Clock::now();
    const double cast = seconds(t_cast0, t_cast1);
    const uint64_t rays = total.primary + total.shadow;
    const double rate = cast > 0 ? double(rays) / cast : 0;
    const int shown_threads = threads > 0 ? threads : int(tbb::global_control::active_value(
                                                          tbb::global_control::max_allowed_parallelism));
    std::fprintf(stderr,
                 "glint_embree_raycast: %s: %zu triangles, %dx%d, %d threads\n"
                 "  load %.3fs, build %.3fs, cast %.3fs, whole process %.3fs\n"
                 "  rays %llu (primary %llu, hits %llu, shadow %llu, occluded %llu): %.3f Mrays/s\n"
                 "  peak RSS %.1f MiB\n",
                 mesh_path.c_str(), indices.size() / 3, width, height, shown_threads, seconds(t_start, t_loaded),
                 seconds(t_loaded, t_built), cast, seconds(t_start, t_end), (unsigned long long)rays,
                 (unsigned long long)total.primary, (unsigned long long)total.hits,
                 (unsigned long long)total.shadow, (unsigned long long)total.occluded, rate / 1e6,
                 usage_self.ru_maxrss / 1024.0);
    const nlohmann::json result = {
        {"mesh", mesh_path.string()},
        {"triangles", indices.size() / 3},
        {"width", width},
        {"height", height},
        {"threads", shown_threads},
        {"cull", cull},
        {"load_s", seconds(t_start, t_loaded)},
        {"build_s", seconds(t_loaded, t_built)},
        {"cast_s", cast},
        {"wall_s", seconds(t_start, t_end)},
        {"primary_rays", total.primary},
        {"hits", total.hits},
        {"shadow_rays", total.shadow},
        {"occluded", total.occluded},
        {"rays", rays},
        {"rays_per_s", rate},
        {"peak_rss_kib", usage_self.ru_maxrss},
    };
    std::printf("%s\n", result.dump().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glint_embree_raycast: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
