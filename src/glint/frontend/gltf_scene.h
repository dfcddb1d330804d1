// The glTF 2.0 front end: a .gltf or .glb file's default scene becomes a glint scene document,
// which the ordinary builder builds like any JSON scene (so plugins, --set, hashing and
// validation are the same). docs/gltf.md lists exactly what maps to what.
#pragma once

#include "glint/contract/document.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace glint {

// .gltf or .glb, in any case.
bool is_gltf_path(const std::filesystem::path& path);

struct GltfScene {
  std::shared_ptr<Document> document;  // a glint scene; its values are located at glTF elements
  std::vector<std::string> warnings;   // what the mapping leaves out ("file (element): warning: ...")
  std::shared_ptr<const void> model;   // the parsed file: hold it while building, mesh shapes reuse it
};

// Throws SceneError naming the file (and the glTF element) when the file cannot be read or a
// value in it cannot be mapped. camera chooses the file's camera by index or name ("": the first
// perspective camera the default scene places).
GltfScene translate_gltf_scene(const std::filesystem::path& path, const std::string& camera = "");
// The same for a file's bytes already in memory (the fuzzer's entry); `path` names it.
GltfScene translate_gltf_bytes(const uint8_t* data, size_t size, const std::filesystem::path& path);

}  // namespace glint
