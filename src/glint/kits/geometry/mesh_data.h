// Triangle mesh data as read from a file or a scene, before it becomes a shape.
#pragma once

#include "glint/math/math.h"
#include "glint/math/transform.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace glint {

struct MeshData {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // empty, or one per position
  std::vector<Vec2> uvs;      // empty, or one per position
  std::vector<uint32_t> indices;  // three per triangle

  size_t triangle_count() const { return indices.size() / 3; }
  // Appends other, moved by transform (normals by its inverse transpose).
  void append(const MeshData& other, const Transform& transform);
};

// Every triangle primitive of every mesh in the default scene of a glTF 2.0 file (.gltf or
// .glb), placed by the node hierarchy's transforms. Throws std::runtime_error naming the file.
MeshData load_gltf_meshes(const std::filesystem::path& path);
// One mesh of a glTF file in its own frame, without any node's transform: every triangle
// primitive of mesh `mesh`, or only primitive `primitive` when it is >= 0.
MeshData load_gltf_mesh(const std::filesystem::path& path, int mesh, int primitive = -1);
// The same from bytes in memory; base_dir resolves external buffers.
MeshData parse_gltf_meshes(const uint8_t* data, size_t size, const std::string& name,
                           const std::filesystem::path& base_dir = {});

}  // namespace glint
