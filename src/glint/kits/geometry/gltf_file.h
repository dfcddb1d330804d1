// Reading glTF 2.0 files through tinygltf with glint's own file callbacks (no path expansion, no
// folders read as files), shared by the mesh loader and the glTF scene front end.
#pragma once

#include "glint/kits/geometry/mesh_data.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
class Node;
}  // namespace tinygltf

namespace glint {

// Parses a .gltf (JSON) or .glb (binary) file held in memory; base_dir resolves external buffers.
// Throws std::runtime_error naming the file.
std::shared_ptr<const tinygltf::Model> parse_gltf_model(const uint8_t* data, size_t size, const std::string& name,
                                                        const std::filesystem::path& base_dir);
// The same from a file. While a caller holds the model of the last file read (and its size and
// time are unchanged) it is handed out again, so the mesh shapes of one glTF scene parse it once.
std::shared_ptr<const tinygltf::Model> load_gltf_model(const std::filesystem::path& path);

// The node placements a glTF scene may expand to: a node shared by several parents is placed once
// per path to it, so 40 nodes can ask for 2^40.
inline constexpr uint64_t kMaxGltfPlacements = uint64_t(1) << 20;
// How many placements the node graph under roots expands to, counted in time linear in the
// graph (each node once), and at most cap + 1. Missing nodes and paths deeper than 256 count
// once: visiting the graph reports them.
uint64_t gltf_node_placements(const tinygltf::Model& model, const std::vector<int>& roots, uint64_t cap);

// For each node, whether the subtree under it holds a node for which `holds` is true, or what a
// walk of it reports (a missing node, a cycle, a path deeper than 256): a walk may skip the others,
// so that a graph multiplying empty nodes costs nothing. Linear in the graph.
std::vector<bool> gltf_subtrees_holding(const tinygltf::Model& model,
                                        const std::function<bool(const tinygltf::Node&)>& holds);

// A node's local matrix: its "matrix", or translation * rotation * scale (glTF 2.0, 5.25).
Mat4 gltf_local_matrix(const tinygltf::Node& node);

// The triangles of one mesh of a model in the mesh's own frame: every primitive, or only the
// given one (primitive >= 0). Throws std::runtime_error naming `name`.
MeshData gltf_mesh_primitives(const tinygltf::Model& model, const std::string& name, int mesh, int primitive);

}  // namespace glint
