#include "glint/kits/geometry/mesh_data.h"

#include "glint/contract/files.h"
#include "glint/kits/geometry/gltf_file.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cstring>
#include <iterator>
#include <mutex>
#include <stdexcept>

namespace glint {

void MeshData::append(const MeshData& other, const Transform& t) {
  const auto base = uint32_t(positions.size());
  for (const Vec3& p : other.positions) positions.push_back(t.point(p));
  if (!other.normals.empty() || !normals.empty()) {
    normals.resize(base, Vec3(0.0));
    for (const Vec3& n : other.normals) normals.push_back(glm::normalize(t.normal(n)));
    normals.resize(positions.size(), Vec3(0.0));
  }
  if (!other.uvs.empty() || !uvs.empty()) {
    uvs.resize(base, Vec2(0.0));
    uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
    uvs.resize(positions.size(), Vec2(0.0));
  }
  for (uint32_t i : other.indices) indices.push_back(base + i);
}

namespace {

// An accessor's elements (2^28: 3 GiB of positions as doubles).
constexpr size_t kMaxAccessorCount = size_t(1) << 28;

struct GltfReader {
  const tinygltf::Model& model;
  std::string file;

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(file + ": " + what); }

  // Reads an accessor as doubles, `components` per element, checking every bound on the way.
  std::vector<double> read(int accessor_index, int components) const {
    if (accessor_index < 0 || size_t(accessor_index) >= model.accessors.size())
      fail("accessor " + std::to_string(accessor_index) + " does not exist");
    const auto& acc = model.accessors[accessor_index];
    if (acc.bufferView < 0 || size_t(acc.bufferView) >= model.bufferViews.size())
      fail("accessor " + std::to_string(accessor_index) + " has no buffer view");
    const auto& view = model.bufferViews[acc.bufferView];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) fail("buffer view without a buffer");
    const auto& buffer = model.buffers[view.buffer];
    const int n = tinygltf::GetNumComponentsInType(acc.type);
    const int size = tinygltf::GetComponentSizeInBytes(acc.componentType);
    const std::string name = "accessor " + std::to_string(accessor_index);
    if (n != components || size <= 0)
      fail(name + " has " + std::to_string(n) + " components, expected " + std::to_string(components));
    if (acc.sparse.isSparse) fail(name + " is sparse, which glint does not read");
    // Every bound checked without arithmetic that could wrap (counts and offsets come from the file).
    const size_t element = size_t(n) * size_t(size);
    if (view.byteStride != 0 && (view.byteStride < element || view.byteStride > 252))
      fail(name + ": its buffer view's byteStride " + std::to_string(view.byteStride) + " is not between its element size " +
           std::to_string(element) + " and 252");
    const size_t stride = view.byteStride ? view.byteStride : element;
    if (view.byteLength > buffer.data.size() || view.byteOffset > buffer.data.size() - view.byteLength)
      fail("buffer view " + std::to_string(acc.bufferView) + " lies outside its buffer");
    if (acc.count > kMaxAccessorCount) fail(name + " has " + std::to_string(acc.count) + " elements, more than glint reads");
    if (acc.count > 0 && (acc.byteOffset > view.byteLength || view.byteLength - acc.byteOffset < element ||
                          (acc.count - 1) > (view.byteLength - acc.byteOffset - element) / stride))
      fail(name + " reads past the end of its buffer");
    const size_t start = view.byteOffset + acc.byteOffset;
    std::vector<double> out(acc.count * n);
    for (size_t i = 0; i < acc.count; ++i)
      for (int c = 0; c < n; ++c) {
        const unsigned char* p = buffer.data.data() + start + i * stride + size_t(c) * size;
        double v = 0;
        switch (acc.componentType) {
          case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); v = f; break; }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p, 4); v = u; break; }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t u; std::memcpy(&u, p, 2); v = u; break; }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = *p; break;
          default: fail("accessor " + std::to_string(accessor_index) + " has an unsupported component type");
        }
        out[i * n + c] = v;
      }
    return out;
  }

  MeshData primitive(const tinygltf::Primitive& prim) const {
    MeshData m;
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) return m;  // points and lines: no surface
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) fail("a mesh primitive has no POSITION");
    const auto p = read(pos->second, 3);
    for (size_t i = 0; i < p.size(); i += 3) m.positions.emplace_back(p[i], p[i + 1], p[i + 2]);
    if (const auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
      const auto n = read(it->second, 3);
      for (size_t i = 0; i < n.size(); i += 3) m.normals.emplace_back(n[i], n[i + 1], n[i + 2]);
      if (m.normals.size() != m.positions.size()) fail("NORMAL and POSITION counts differ");
    }
    if (const auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
      const auto t = read(it->second, 2);
      for (size_t i = 0; i < t.size(); i += 2) m.uvs.emplace_back(t[i], 1.0 - t[i + 1]);
      if (m.uvs.size() != m.positions.size()) fail("TEXCOORD_0 and POSITION counts differ");
    }
    if (prim.indices >= 0) {
      if (size_t(prim.indices) < model.accessors.size() &&
          model.accessors[size_t(prim.indices)].componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        fail("accessor " + std::to_string(prim.indices) + ": indices must be unsigned integers, not floats");
      for (double i : read(prim.indices, 1)) {
        if (i >= double(m.positions.size()))
          fail("index " + std::to_string(uint64_t(i)) + " is past the " + std::to_string(m.positions.size()) + " vertices");
        m.indices.push_back(uint32_t(i));
      }
    } else {
      for (uint32_t i = 0; i < m.positions.size(); ++i) m.indices.push_back(i);
    }
    if (m.indices.size() % 3) fail("a triangle primitive has " + std::to_string(m.indices.size()) + " indices");
    return m;
  }

  std::vector<bool> holds_mesh{};  // per node: visit() skips the subtrees that place nothing

  void visit(int index, const Transform& parent, MeshData& out, int depth) const {
    if (index < 0 || size_t(index) >= model.nodes.size()) fail("node " + std::to_string(index) + " does not exist");
    if (depth > 256) fail("the node hierarchy is deeper than 256 (a cycle?)");
    if (!holds_mesh[size_t(index)]) return;
    const auto& node = model.nodes[index];
    const Transform t = parent * Transform(gltf_local_matrix(node));
    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= model.meshes.size()) fail("node " + std::to_string(index) + " names a missing mesh");
      for (const auto& prim : model.meshes[node.mesh].primitives) out.append(primitive(prim), t);
    }
    for (int child : node.children) visit(child, t, out, depth + 1);
  }
};

// File access for tinygltf's external buffers. Its defaults expand paths with wordexp (which
// runs command substitutions written in a URI) and read a folder as a file of absurd size.
bool file_exists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}
std::string expand_path(const std::string& path, void*) { return path; }
// Buffers come from the folders the scene may read, regular files only, within the size limit.
bool read_buffer_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  try {
    if (const std::string problem = read_scope_problem(path); !problem.empty())
      throw std::runtime_error("refused to read a buffer: " + problem);
    const std::string bytes = read_whole_file(path, kMaxDataFileBytes);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const std::exception& e) {
    if (err) *err += std::string(e.what()) + "\n";
    return false;
  }
}
bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "glint does not write glTF files\n";
  return false;
}

}  // namespace

std::shared_ptr<const tinygltf::Model> parse_gltf_model(const uint8_t* data, size_t size, const std::string& name,
                                                        const std::filesystem::path& base_dir) {
  tinygltf::TinyGLTF loader;
  // Images stay encoded (textures are read through OpenImageIO); their bytes are kept, so that an
  // image inside the file can be handed to it (kits/texturing/gltf_image.h). tinygltf does not
  // check that an image's buffer view lies inside its buffer: bytes past it are not copied.
  auto model = std::make_shared<tinygltf::Model>();
  loader.SetImageLoader(
      [](tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes, int size,
         void* user) {
        const auto& m = *static_cast<const tinygltf::Model*>(user);
        if (image->bufferView >= 0) {
          const auto& view = m.bufferViews.at(size_t(image->bufferView));
          const auto& buffer = m.buffers.at(size_t(view.buffer));
          if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
            return true;  // left empty: reading the image says it holds no data
        }
        if (bytes && size > 0) image->image.assign(bytes, bytes + size);
        return true;
      },
      model.get());
  loader.SetFsCallbacks(tinygltf::FsCallbacks{file_exists, expand_path, read_buffer_file, write_whole_file, nullptr});
  std::string err, warn;
  if (size > std::numeric_limits<unsigned int>::max()) throw std::runtime_error(name + ": larger than 4 GiB");
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  size_t first = 0;
  while (first < size && std::isspace(data[first])) ++first;
  if (!binary && (first == size || data[first] != '{'))
    throw std::runtime_error(name + ": not a glTF file (neither a binary glTF header nor JSON)");
  if (binary && size >= 8) {
    uint32_t version = 0;
    std::memcpy(&version, data + 4, 4);
    if (version != 2)
      throw std::runtime_error(name + ": a binary glTF of version " + std::to_string(version) + " (glint reads version 2)");
  }
  const bool ok = binary ? loader.LoadBinaryFromMemory(model.get(), &err, &warn, data, unsigned(size), base_dir.string())
                         : loader.LoadASCIIFromString(model.get(), &err, &warn, reinterpret_cast<const char*>(data),
                                                      unsigned(size), base_dir.string());
  while (!err.empty() && std::isspace(static_cast<unsigned char>(err.back()))) err.pop_back();
  if (const auto bracket = err.find("[json.exception"); bracket != std::string::npos)  // nlohmann's tag
    if (const auto end = err.find("] ", bracket); end != std::string::npos) err.erase(bracket, end + 2 - bracket);
  for (char& c : err)
    if (static_cast<unsigned char>(c) >= 0x80 || (c < 0x20 && c != '\n')) c = '?';  // no raw bytes in messages
  if (!ok) throw std::runtime_error(name + ": cannot read glTF: " + (err.empty() ? "unknown error" : err));
  if (model->asset.version.rfind("2.", 0) != 0)
    throw std::runtime_error(name + ": glTF version \"" + model->asset.version + "\" (glint reads 2.x)");
  return model;
}

MeshData parse_gltf_meshes(const uint8_t* data, size_t size, const std::string& name,
                           const std::filesystem::path& base_dir) {
  const auto model_ptr = parse_gltf_model(data, size, name, base_dir);
  const tinygltf::Model& model = *model_ptr;
  GltfReader reader{model, name};
  MeshData out;
  try {
    if (!model.scenes.empty()) {
      const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
      if (size_t(s) >= model.scenes.size()) reader.fail("the default scene does not exist");
      const auto& roots = model.scenes[size_t(s)].nodes;
      if (gltf_node_placements(model, roots, kMaxGltfPlacements) > kMaxGltfPlacements)
        reader.fail("the node graph places more than " + std::to_string(kMaxGltfPlacements) +
                    " nodes (nodes shared by many parents multiply)");
      reader.holds_mesh = gltf_subtrees_holding(model, [](const tinygltf::Node& n) { return n.mesh >= 0; });
      for (int n : roots) reader.visit(n, Transform(), out, 0);
    } else {
      for (const auto& mesh : model.meshes)
        for (const auto& prim : mesh.primitives) out.append(reader.primitive(prim), Transform());
    }
  } catch (const std::invalid_argument& e) {
    reader.fail(std::string("bad node transform: ") + e.what());
  }
  if (out.indices.empty()) reader.fail("holds no triangles");
  return out;
}

namespace {

uint64_t placements_under(const tinygltf::Model& model, int node, int depth, uint64_t cap, std::vector<uint64_t>& memo) {
  if (node < 0 || size_t(node) >= model.nodes.size() || depth > 256) return 1;
  constexpr uint64_t kOnPath = ~uint64_t(0);  // a cycle: counted once, reported by the visit
  if (memo[size_t(node)] == kOnPath) return 1;
  if (memo[size_t(node)]) return memo[size_t(node)];
  memo[size_t(node)] = kOnPath;
  uint64_t total = 1;
  for (int child : model.nodes[size_t(node)].children)
    total = std::min(total + placements_under(model, child, depth + 1, cap, memo), cap + 1);
  return memo[size_t(node)] = total;
}

}  // namespace

std::vector<bool> gltf_subtrees_holding(const tinygltf::Model& model,
                                        const std::function<bool(const tinygltf::Node&)>& holds) {
  enum : signed char { kUnknown, kNo, kYes, kOnPath };
  std::vector<signed char> memo(model.nodes.size(), kUnknown);
  const std::function<bool(int, int)> under = [&](int node, int depth) {
    if (node < 0 || size_t(node) >= model.nodes.size() || depth > 256) return true;  // the walk reports it
    signed char& m = memo[size_t(node)];
    if (m == kOnPath) return true;  // a cycle
    if (m != kUnknown) return m == kYes;
    m = kOnPath;
    bool found = holds(model.nodes[size_t(node)]);
    for (int child : model.nodes[size_t(node)].children) found = under(child, depth + 1) || found;
    m = found ? kYes : kNo;
    return found;
  };
  std::vector<bool> out(model.nodes.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = under(int(i), 0);
  return out;
}

uint64_t gltf_node_placements(const tinygltf::Model& model, const std::vector<int>& roots, uint64_t cap) {
  std::vector<uint64_t> memo(model.nodes.size(), 0);
  uint64_t total = 0;
  for (int root : roots) total = std::min(total + placements_under(model, root, 0, cap, memo), cap + 1);
  return total;
}

Mat4 gltf_local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column by column, as glm
  Mat4 m(1.0);
  if (node.translation.size() == 3) m = glm::translate(m, Vec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)
    m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  if (node.scale.size() == 3) m = glm::scale(m, Vec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

MeshData gltf_mesh_primitives(const tinygltf::Model& model, const std::string& name, int mesh, int primitive) {
  GltfReader reader{model, name};
  if (mesh < 0 || size_t(mesh) >= model.meshes.size())
    reader.fail("there is no mesh " + std::to_string(mesh) + " (the file has " + std::to_string(model.meshes.size()) +
                ")");
  const auto& prims = model.meshes[size_t(mesh)].primitives;
  if (primitive >= 0 && size_t(primitive) >= prims.size())
    reader.fail("mesh " + std::to_string(mesh) + " has no primitive " + std::to_string(primitive) + " (it has " +
                std::to_string(prims.size()) + ")");
  MeshData out;
  for (size_t i = 0; i < prims.size(); ++i)
    if (primitive < 0 || size_t(primitive) == i) out.append(reader.primitive(prims[i]), Transform());
  if (out.indices.empty())
    reader.fail("mesh " + std::to_string(mesh) + (primitive >= 0 ? " primitive " + std::to_string(primitive) : "") +
                " holds no triangles");
  return out;
}

namespace {

std::string read_bytes(const std::filesystem::path& path) { return read_whole_file(path, kMaxDataFileBytes); }
const uint8_t* data_of(const std::string& bytes) { return reinterpret_cast<const uint8_t*>(bytes.data()); }

}  // namespace

std::shared_ptr<const tinygltf::Model> load_gltf_model(const std::filesystem::path& path) {
  struct Cached {
    std::filesystem::path path;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type time;
    std::weak_ptr<const tinygltf::Model> model;  // alive while a scene being built holds it
  };
  static std::mutex mutex;
  static Cached cached;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const auto time = std::filesystem::last_write_time(path, ec);
  {
    std::lock_guard lock(mutex);
    if (!ec && cached.path == path && cached.size == size && cached.time == time)
      if (auto model = cached.model.lock()) return model;
  }
  const auto bytes = read_bytes(path);
  auto model = parse_gltf_model(data_of(bytes), bytes.size(), path.string(), path.parent_path());
  if (!ec) {
    std::lock_guard lock(mutex);
    cached = {path, size, time, model};
  }
  return model;
}

MeshData load_gltf_mesh(const std::filesystem::path& path, int mesh, int primitive) {
  return gltf_mesh_primitives(*load_gltf_model(path), path.string(), mesh, primitive);
}

MeshData load_gltf_meshes(const std::filesystem::path& path) {
  const auto bytes = read_bytes(path);
  return parse_gltf_meshes(data_of(bytes), bytes.size(), path.string(), path.parent_path());
}

}  // namespace glint
