// A triangle mesh from a glTF 2.0 file or inline arrays.
#include "glint/contract/plugin.h"
#include "glint/kits/geometry/triangle_mesh.h"

namespace glint {
namespace {

MeshData inline_data(const Params& p) {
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

std::unique_ptr<Shape> make_mesh(const Params& p) {
  if (p.has("file") == p.has("positions"))
    p.fail(p.has("file") ? "positions" : "file", "give either \"file\" (glTF) or inline \"positions\" and \"indices\"");
  if (p.has("primitive") && !p.has("mesh")) p.fail("primitive", "needs \"mesh\" too");
  if (p.has("mesh") && !p.has("file")) p.fail("mesh", "selects a mesh of a glTF \"file\"");
  MeshData data;
  if (p.has("file")) {
    const std::filesystem::path file = p.get_path("file");
    try {
      data = p.has("mesh") ? load_gltf_mesh(file, int(p.get_int("mesh")), p.has("primitive") ? int(p.get_int("primitive")) : -1)
                           : load_gltf_meshes(file);
    } catch (const std::exception& e) {
      p.fail("file", e.what());
    }
  } else {
    data = inline_data(p);
  }
  return std::make_unique<TriangleMesh>(data, p.get_transform("transform"), p, p.has("file") ? "file" : "positions",
                                        p.get_bool("smooth"));
}

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "mesh", "A triangle mesh from a glTF 2.0 file (.gltf/.glb) or inline arrays.",
             {
                 {"file", ParamType::Path, Default::none(), "glTF 2.0 file; every mesh of its default scene"},
                 {"mesh", ParamType::Int, Default::none(),
                  "Only this mesh of the file (index), in its own frame: no node transform", Range::non_negative()},
                 {"primitive", ParamType::Int, Default::none(), "Only this primitive (index) of \"mesh\"",
                  Range::non_negative()},
                 {"positions", ParamType::Floats, Default::none(), "Inline vertex positions, x y z per vertex"},
                 {"indices", ParamType::Ints, Default::none(), "Inline triangle indices, three per triangle",
                  Range::non_negative()},
                 {"normals", ParamType::Floats, Default::none(), "Inline vertex normals for smooth shading"},
                 {"uvs", ParamType::Floats, Default::none(), "Inline texture coordinates, u v per vertex"},
                 {"smooth", ParamType::Bool, false, "Compute smooth vertex normals when the mesh has none"},
             }},
      [](const Params& p) { return make_mesh(p); });
}
