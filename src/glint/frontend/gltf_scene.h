// The glTF 2.0 front end: a .gltf or .glb file's default scene becomes a glint scene document,
// which the ordinary builder builds like any JSON scene (so plugins, --set, hashing and
// validation are the same). docs/gltf.md lists exactly what maps to what.
#pragma once

#include "glint/contract/document.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace glint {

// .gltf or .glb, in any case.
bool is_gltf_path(const std::filesystem::path& path);

// Whether a glTF file is a scene rather than an asset: some node of it holds a camera. Reads only
// the JSON (not the buffers). A file that is not readable JSON counts as a scene, so that
// rendering it reports the error instead of skipping it in silence.
bool gltf_has_camera(const std::filesystem::path& path);

struct GltfScene {
  std::shared_ptr<Document> document;  // a glint scene; its values are located at glTF elements
  std::vector<std::string> warnings;   // what the mapping leaves out ("file (element): warning: ...")
  std::shared_ptr<const void> model;   // the parsed file: hold it while building, mesh shapes reuse it
};

// Throws SceneError naming the file (and the glTF element) when the file cannot be read or has no
// perspective camera in its default scene.
GltfScene translate_gltf_scene(const std::filesystem::path& path);

}  // namespace glint
