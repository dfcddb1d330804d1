#include "glint/frontend/gltf_scene.h"
#include "glint/contract/files.h"

#include "glint/kits/geometry/gltf_file.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>

namespace glint {

namespace fs = std::filesystem;

bool is_gltf_path(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".gltf" || ext == ".glb";
}

namespace {

constexpr int kDefaultFilmHeight = 480;
constexpr int kDefaultSpp = 16;  // physically based materials are path traced: 1 sample is noise
constexpr double kDefaultFov = 40;  // degrees, vertical, for a file without a camera

Json vec3(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

// glint's "matrix" transform step: 16 numbers row by row (glm stores columns).
Json matrix_step(const Mat4& m) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) rows.push_back(m[c][r]);
  return Json::array({Json{{"matrix", rows}}});
}

// A number member of a glTF extension object, or the fallback when absent.
double extension_number(const tinygltf::ExtensionMap& extensions, const std::string& extension, const std::string& key,
                        double fallback) {
  const auto it = extensions.find(extension);
  if (it == extensions.end() || !it->second.IsObject() || !it->second.Has(key)) return fallback;
  const tinygltf::Value& v = it->second.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

class Translator {
 public:
  Translator(const tinygltf::Model& model, const fs::path& path, std::string chosen_camera)
      : model_(model), path_(path), name_(path.string()), chosen_camera_(std::move(chosen_camera)) {}

  std::shared_ptr<Document> translate() {
    if (model_.scenes.empty()) fail("", "has no scene, so no camera to render from");
    const int s = model_.defaultScene >= 0 ? model_.defaultScene : 0;
    if (size_t(s) >= model_.scenes.size()) fail("", "the default scene " + std::to_string(s) + " does not exist");
    const auto& roots = model_.scenes[size_t(s)].nodes;
    if (gltf_node_placements(model_, roots, kMaxGltfPlacements) > kMaxGltfPlacements)
      fail("", "the node graph places more than " + std::to_string(kMaxGltfPlacements) +
                   " nodes (nodes shared by many parents multiply)");
    check_extensions();
    // Subtrees without a mesh, camera or light are skipped (visit() still reports faults).
    holds_something_ = gltf_subtrees_holding(model_, [](const tinygltf::Node& n) {
      return n.mesh >= 0 || n.camera >= 0 || n.extensions.count("KHR_lights_punctual") > 0;
    });
    for (int n : roots) visit(n, Mat4(1.0), 0);
    if (!chosen_camera_.empty() && !camera_found_) {
      std::string known;
      for (size_t i = 0; i < model_.cameras.size(); ++i)
        known += (known.empty() ? "" : ", ") + label("camera", i, model_.cameras[i].name);
      fail("", "--camera " + chosen_camera_ + ": no perspective camera of the default scene has that index or name" +
                   (known.empty() ? " (the file has no cameras)" : " (cameras: " + known + ")"));
    }
    if (!camera_found_) frame_bounds();
    if (lights_.empty()) {
      lights_.push_back({{"type", "environment"}, {"color", 1.0}});
      light_labels_.push_back("");
      warnings.push_back(name_ + ": warning: it has no lights; lit by a uniform white environment (radiance 1)");
    }
    // A glTF file says nothing of light transport: its physically based materials get the
    // integrator that covers what the scene holds.
    Json root{{"film", film_},           {"camera", camera_}, {"integrator", {{"type", "auto"}}},
              {"materials", materials_}, {"shapes", shapes_}, {"lights", lights_}};
    auto doc = Document::from_json(std::move(root), name_, path_.parent_path());
    const Json& r = doc->root();
    doc->locate(r["camera"], where(camera_label_));
    doc->locate(r["film"], where(camera_label_));
    for (const auto& [key, label] : material_labels_) doc->locate(r["materials"][key], where(label));
    for (size_t i = 0; i < shape_labels_.size(); ++i) doc->locate(r["shapes"][i], where(shape_labels_[i]));
    for (size_t i = 0; i < light_labels_.size(); ++i) doc->locate(r["lights"][i], where(light_labels_[i]));
    return doc;
  }

  std::vector<std::string> warnings;

 private:
  SourceLocation where(const std::string& element) const {
    return {element.empty() ? name_ : name_ + " (" + element + ")", 0};
  }
  [[noreturn]] void fail(const std::string& element, const std::string& message) const {
    throw SceneError(where(element), message);
  }
  void warn_once(const std::string& topic, const std::string& element, const std::string& message) {
    if (warned_.insert(topic).second) warnings.push_back(where(element).str() + ": warning: " + message);
  }
  static std::string label(const char* kind, size_t index, const std::string& name) {
    return std::string(kind) + " " + std::to_string(index) + (name.empty() ? "" : " \"" + name + "\"");
  }

  void visit(int index, const Mat4& parent, int depth) {
    if (index < 0 || size_t(index) >= model_.nodes.size()) fail("", "node " + std::to_string(index) + " does not exist");
    const auto& node = model_.nodes[size_t(index)];
    const std::string node_label = label("node", size_t(index), node.name);
    if (depth > 256) fail(node_label, "the node hierarchy is deeper than 256 (a cycle?)");
    if (!holds_something_[size_t(index)]) return;
    const Mat4 world = parent * gltf_local_matrix(node);  // the parent's frame holds the child's
    if (node.camera >= 0) camera(node.camera, world, node_label);
    if (node.mesh >= 0) mesh(node.mesh, world, node_label);
    if (const auto it = node.extensions.find("KHR_lights_punctual"); it != node.extensions.end())
      if (it->second.IsObject() && it->second.Has("light")) {
        const tinygltf::Value& v = it->second.Get("light");
        const double light = v.IsNumber() ? v.GetNumberAsDouble() : -1;
        if (!(light >= 0 && light < double(model_.lights.size()) && light == std::floor(light)))
          fail(node_label, "names a KHR_lights_punctual light that does not exist");
        this->light(size_t(light), world, node_label);
      }
    for (int child : node.children) visit(child, world, depth + 1);
  }

  // An extension the file requires that glint does not render is an error naming it; one it only
  // uses is a warning, once for them all (glTF 2.0, 3.12).
  void check_extensions() {
    static const std::set<std::string> kRendered = {
        "KHR_lights_punctual",      "KHR_materials_emissive_strength",     "KHR_materials_ior",
        "KHR_materials_specular",   "KHR_materials_pbrSpecularGlossiness", "KHR_materials_transmission",
        "KHR_texture_transform"};
    for (const std::string& e : model_.extensionsRequired)
      if (!kRendered.count(e)) fail("", "requires the extension " + e + ", which glint does not support");
    std::string ignored;
    for (const std::string& e : model_.extensionsUsed)
      if (!kRendered.count(e)) ignored += (ignored.empty() ? "" : ", ") + e;
    if (!ignored.empty()) warnings.push_back(name_ + ": warning: extensions not rendered, ignored: " + ignored);
  }

  // The primitive's POSITION bounds (glTF requires its accessor's min and max), placed.
  void extend_bounds(const tinygltf::Primitive& prim, const Mat4& world) {
    const auto it = prim.attributes.find("POSITION");
    if (it == prim.attributes.end() || it->second < 0 || size_t(it->second) >= model_.accessors.size()) return;
    const tinygltf::Accessor& a = model_.accessors[size_t(it->second)];
    if (a.minValues.size() != 3 || a.maxValues.size() != 3) return;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p(corner & 1 ? a.maxValues[0] : a.minValues[0], corner & 2 ? a.maxValues[1] : a.minValues[1],
                   corner & 4 ? a.maxValues[2] : a.minValues[2]);
      const Vec3 q(world * Vec4(p, 1.0));
      if (is_finite(q)) bounds_.extend(q);
    }
  }

  // A file without a camera (an asset): a camera in front of the scene, 20 degrees above it (glTF's
  // front is +Z, its up +Y), far enough that the bounding sphere fills the vertical field of view.
  void frame_bounds() {
    if (orthographic_seen_) warn_once("orthographic", "", "orthographic cameras are not supported; framed instead");
    if (bounds_.empty())
      fail("", "has no camera in its default scene and no mesh to frame with one");
    const Vec3 centre = 0.5 * (bounds_.lo + bounds_.hi);
    const double radius = std::max(0.5 * glm::length(bounds_.hi - bounds_.lo), 1e-6);
    const Vec3 direction(0, std::sin(radians(20)), std::cos(radians(20)));
    const double distance = 1.05 * radius / std::sin(radians(kDefaultFov / 2));
    camera_ = {{"type", "pinhole"},
               {"position", vec3(centre + distance * direction)},
               {"look_at", vec3(centre)},
               {"fov", kDefaultFov}};
    camera_label_ = "";
    warnings.push_back(name_ + ": warning: it has no camera; framed from the front (+Z), 20 degrees above its "
                               "bounds' centre");
  }

  // glTF cameras look down their local -Z with +Y up (glTF 2.0, 3.10.1).
  void camera(int index, const Mat4& world, const std::string& node_label) {
    if (size_t(index) >= model_.cameras.size()) fail(node_label, "names a camera that does not exist");
    const auto& cam = model_.cameras[size_t(index)];
    if (cam.type != "perspective") {
      orthographic_seen_ = true;
      warn_once("orthographic", node_label, "orthographic cameras are not supported; skipped");
      return;
    }
    if (!chosen_camera_.empty() && chosen_camera_ != cam.name && chosen_camera_ != std::to_string(index)) return;
    if (camera_found_) {
      warn_once("cameras", node_label,
                "glint renders from the first perspective camera (--camera chooses another); the others are ignored");
      return;
    }
    camera_found_ = true;
    camera_label_ = node_label + ", " + label("camera", size_t(index), cam.name);
    const Vec3 position(world[3]);
    const Vec3 forward = Mat3(world) * Vec3(0, 0, -1), up = Mat3(world) * Vec3(0, 1, 0);
    if (!(glm::length(forward) > 0) || !(glm::length(up) > 0) || !is_finite(position))
      fail(camera_label_, "the camera's node transform is degenerate");
    camera_ = {{"type", "pinhole"},
               {"position", vec3(position)},
               {"look_at", vec3(position + glm::normalize(forward))},
               {"up", vec3(glm::normalize(up))},
               {"fov", cam.perspective.yfov * 180 / kPi}};
    if (cam.perspective.aspectRatio > 0) {
      const double width = std::round(kDefaultFilmHeight * cam.perspective.aspectRatio);
      film_["width"] = int(std::clamp(width, 1.0, 32768.0));
      film_["height"] = kDefaultFilmHeight;
    }
  }

  void mesh(int index, const Mat4& world, const std::string& node_label) {
    if (size_t(index) >= model_.meshes.size()) fail(node_label, "names a mesh that does not exist");
    const auto& mesh = model_.meshes[size_t(index)];
    for (size_t i = 0; i < mesh.primitives.size(); ++i) {
      const auto& prim = mesh.primitives[i];
      const std::string prim_label = node_label + ", " + label("mesh", size_t(index), mesh.name) + " primitive " +
                                     std::to_string(i);
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
        warn_once("mode", prim_label, "only triangle primitives are rendered; points, lines, strips and fans are not");
        continue;
      }
      Json shape{{"type", "mesh"},
                 {"file", path_.filename().string()},
                 {"mesh", index},
                 {"primitive", int(i)},
                 {"transform", matrix_step(world)},
                 {"material", material(prim.material, prim_label)},
                 {"name", (mesh.name.empty() ? "mesh " + std::to_string(index) : mesh.name) +
                              (mesh.primitives.size() > 1 ? "/" + std::to_string(i) : "")}};
      shapes_.push_back(std::move(shape));
      shape_labels_.push_back(prim_label);
      extend_bounds(prim, world);
    }
  }

  // The name under "materials" of glTF material `index` (-1: glTF's default material).
  std::string material(int index, const std::string& user) {
    if (const auto it = material_keys_.find(index); it != material_keys_.end()) return it->second;
    if (index >= 0 && size_t(index) >= model_.materials.size()) fail(user, "names a material that does not exist");
    static const tinygltf::Material gltf_default;  // glTF 2.0, 3.9.6: metallic 1, roughness 1, white
    const tinygltf::Material& m = index >= 0 ? model_.materials[size_t(index)] : gltf_default;
    const std::string element = index >= 0 ? label("material", size_t(index), m.name) : "default material";
    std::string key = m.name.empty() ? (index >= 0 ? "material " + std::to_string(index) : "default") : m.name;
    while (materials_.contains(key)) key += "'";
    material_keys_[index] = key;
    materials_[key] = map_material(m, element);
    material_labels_.emplace_back(key, element);
    return key;
  }

  // glTF's metallic-roughness model is glint's principled material, parameter for parameter
  // (docs/gltf.md); transmission is still glass. Emission and the normal texture are parameters
  // every glint material has, so they go on whichever the model becomes.
  Json map_material(const tinygltf::Material& m, const std::string& element) {
    if (m.occlusionTexture.index >= 0)
      warn_once("occlusion", element, "occlusion textures are ignored: the renderer traces the occlusion they bake");
    if (m.alphaMode == "MASK" || m.alphaMode == "BLEND")
      warn_once("alpha", element, "alphaMode " + m.alphaMode + " is not rendered; surfaces are opaque");
    Json out = map_model(m, element);
    const auto& e = m.emissiveFactor;
    const bool emissive = std::any_of(e.begin(), e.end(), [](double v) { return v != 0; });
    if (emissive && e.size() == 3) {
      out["emission"] = texture_or(m.emissiveTexture, Json::array({e[0], e[1], e[2]}), "sRGB", element);
      out["emission_strength"] = extension_number(m.extensions, "KHR_materials_emissive_strength", "emissiveStrength", 1);
      if (!m.doubleSided) out["emission_two_sided"] = false;  // its back faces are not there to see
    }
    if (m.normalTexture.index >= 0) {
      tinygltf::TextureInfo normal;
      normal.index = m.normalTexture.index;
      normal.texCoord = m.normalTexture.texCoord;
      normal.extensions = m.normalTexture.extensions;
      out["normal_map"] = texture_or(normal, 1.0, "raw", element);
      if (m.normalTexture.scale != 1) out["normal_scale"] = m.normalTexture.scale;
    }
    return out;
  }

  Json map_model(const tinygltf::Material& m, const std::string& element) {
    const auto& pbr = m.pbrMetallicRoughness;
    const auto& f = pbr.baseColorFactor;
    const Json factor = f.size() >= 3 ? Json::array({f[0], f[1], f[2]}) : Json::array({1.0, 1.0, 1.0});
    const double ior = extension_number(m.extensions, "KHR_materials_ior", "ior", 1.5);
    const double transmission = extension_number(m.extensions, "KHR_materials_transmission", "transmissionFactor", 0);
    if (transmission >= 0.5) return {{"type", "glass"}, {"ior", ior}, {"tint", factor}};
    if (const auto it = m.extensions.find("KHR_materials_pbrSpecularGlossiness"); it != m.extensions.end())
      return specular_glossiness(it->second, element);
    Json out{{"type", "principled"},
             {"base_color", texture_or(pbr.baseColorTexture, factor, "sRGB", element)},
             {"metallic", pbr.metallicFactor},
             {"roughness", pbr.roughnessFactor},
             {"ior", ior}};
    if (pbr.metallicRoughnessTexture.index >= 0)
      out["metallic_roughness"] = texture_or(pbr.metallicRoughnessTexture, 1.0, "raw", element);
    if (const auto it = m.extensions.find("KHR_materials_specular"); it != m.extensions.end()) {
      out["specular"] = extension_number(m.extensions, "KHR_materials_specular", "specularFactor", 1);
      if (it->second.IsObject() && it->second.Has("specularColorFactor")) {
        const tinygltf::Value& c = it->second.Get("specularColorFactor");
        if (c.IsArray() && c.ArrayLen() == 3 && c.Get(0).IsNumber() && c.Get(1).IsNumber() && c.Get(2).IsNumber())
          out["specular_color"] = Json::array({c.Get(0).GetNumberAsDouble(), c.Get(1).GetNumberAsDouble(),
                                               c.Get(2).GetNumberAsDouble()});
      }
      if (it->second.IsObject() && (it->second.Has("specularTexture") || it->second.Has("specularColorTexture")))
        warn_once("specular textures", element, "KHR_materials_specular's textures are not mapped; its factors are");
    }
    return out;
  }

  // KHR_materials_pbrSpecularGlossiness (which takes precedence over the metallic-roughness values
  // beside it): a dielectric whose F0 is the specular colour, as principled's specular_color
  // scales the F0 of ior 1.5 (0.04), over a base of the diffuse colour; roughness 1 - glossiness.
  Json specular_glossiness(const tinygltf::Value& v, const std::string& element) {
    const auto numbers = [&](const char* key, size_t n, double fallback) {
      std::vector<double> out(n, fallback);
      if (v.IsObject() && v.Has(key) && v.Get(key).IsArray() && v.Get(key).ArrayLen() >= n)
        for (size_t i = 0; i < n; ++i)
          if (v.Get(key).Get(int(i)).IsNumber()) out[i] = v.Get(key).Get(int(i)).GetNumberAsDouble();
      return out;
    };
    const auto diffuse = numbers("diffuseFactor", 3, 1), specular = numbers("specularFactor", 3, 1);
    const double glossiness = v.IsObject() && v.Has("glossinessFactor") && v.Get("glossinessFactor").IsNumber()
                                  ? v.Get("glossinessFactor").GetNumberAsDouble()
                                  : 1.0;
    const auto index = [&](const tinygltf::Value& t, const char* key, int fallback) {
      if (!t.Has(key)) return fallback;
      const double d = t.Get(key).IsNumber() ? t.Get(key).GetNumberAsDouble() : -1;
      if (!(d >= 0 && d < 1e9 && d == std::floor(d)))
        fail(element, std::string("diffuseTexture's ") + key + " is not an index");
      return int(d);
    };
    tinygltf::TextureInfo diffuse_texture;
    if (v.IsObject() && v.Has("diffuseTexture") && v.Get("diffuseTexture").IsObject()) {
      diffuse_texture.index = index(v.Get("diffuseTexture"), "index", -1);
      diffuse_texture.texCoord = index(v.Get("diffuseTexture"), "texCoord", 0);
    }
    if (v.IsObject() && v.Has("specularGlossinessTexture"))
      warn_once("specular-glossiness texture", element,
                "KHR_materials_pbrSpecularGlossiness's specularGlossinessTexture is not mapped; its factors are");
    const double kF0OfIor15 = 0.04;
    const Json base = Json::array({diffuse[0], diffuse[1], diffuse[2]});
    const Json f0 = Json::array({specular[0] / kF0OfIor15, specular[1] / kF0OfIor15, specular[2] / kF0OfIor15});
    return {{"type", "principled"},   {"base_color", texture_or(diffuse_texture, base, "sRGB", element)},
            {"metallic", 0},          {"roughness", 1 - glossiness},
            {"ior", 1.5},             {"specular_color", f0}};
  }

  // A glTF texture reference as a glint image texture scaled by the factor (the factor alone when
  // there is no texture).
  Json texture_or(const tinygltf::TextureInfo& info, const Json& factor, const char* colorspace,
                  const std::string& element) {
    if (info.index < 0) return factor;
    if (size_t(info.index) >= model_.textures.size()) fail(element, "names a texture that does not exist");
    const tinygltf::Texture& texture = model_.textures[size_t(info.index)];
    if (texture.source < 0 || size_t(texture.source) >= model_.images.size())
      fail(element, "names a texture whose image does not exist");
    const tinygltf::Image& image = model_.images[size_t(texture.source)];
    // An image inside the file (a .glb's buffer, a data: URI) is read from the glTF by index.
    const bool inside = image.uri.empty() || image.uri.rfind("data:", 0) == 0;
    if (info.texCoord != 0) warn_once("texcoord", element, "only TEXCOORD_0 is read; other texture coordinates use it");
    Json node{{"type", "image"}, {"file", inside ? path_.filename().string() : decode_uri(image.uri)},
              {"colorspace", colorspace}};
    if (inside) node["gltf_image"] = texture.source;
    if (const auto t = info.extensions.find("KHR_texture_transform"); t != info.extensions.end())
      texture_transform(t->second, node, element);
    if (factor != Json(1.0) && factor != Json::array({1.0, 1.0, 1.0})) node["scale"] = factor;
    if (texture.sampler >= 0 && size_t(texture.sampler) < model_.samplers.size()) {
      const tinygltf::Sampler& sampler = model_.samplers[size_t(texture.sampler)];
      if (sampler.wrapS != sampler.wrapT)
        warn_once("wrap", element, "a sampler's wrapS and wrapT differ; glint wraps both as wrapS says");
      node["wrap"] = sampler.wrapS == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? "clamp"
                     : sampler.wrapS == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? "mirror"
                                                                              : "periodic";
    }
    return node;
  }

  // KHR_texture_transform, uv' = offset + R(rotation) scale uv in glTF's uv (v down), as glint's
  // uv_scale, uv_rotate and uv_offset in its own (v up): conjugated by the flip v -> 1 - v, the
  // rotation is glint's counter-clockwise one and the offset moves (docs/gltf.md).
  void texture_transform(const tinygltf::Value& t, Json& node, const std::string& element) {
    if (!t.IsObject()) return;
    const auto pair = [&](const char* key, double fallback) {
      Vec2 v(fallback);
      if (t.Has(key) && t.Get(key).IsArray() && t.Get(key).ArrayLen() == 2)
        for (int i = 0; i < 2; ++i)
          if (t.Get(key).Get(i).IsNumber()) v[i] = t.Get(key).Get(i).GetNumberAsDouble();
      return v;
    };
    const Vec2 offset = pair("offset", 0), scale = pair("scale", 1);
    const bool rotated = t.Has("rotation") && t.Get("rotation").IsNumber();
    const double rotation = rotated ? t.Get("rotation").GetNumberAsDouble() : 0;
    if (t.Has("texCoord")) warn_once("texcoord", element, "only TEXCOORD_0 is read; other texture coordinates use it");
    if (!(scale.x != 0 && scale.y != 0 && std::isfinite(scale.x + scale.y + offset.x + offset.y + rotation)))
      fail(element, "a KHR_texture_transform with a zero or non-finite value");
    // glTF's R(r) = [[cos r, sin r], [-sin r, cos r]] turns uv clockwise in a v-down frame.
    const double c = std::cos(rotation), s = std::sin(rotation);
    const Vec2 r_s_e(s * scale.y, c * scale.y);  // R(r) S (0, 1)
    node["uv_scale"] = Json::array({scale.x, scale.y});
    node["uv_rotate"] = rotation * 180 / kPi;
    node["uv_offset"] = Json::array({r_s_e.x + offset.x, -r_s_e.y + 1 - offset.y});
  }

  // A URI reference to a file beside the glTF: its %XX escapes decoded (glTF 2.0, 2.8.1).
  static std::string decode_uri(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
      if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uchar(uri[i + 1])) && std::isxdigit(uchar(uri[i + 2]))) {
        out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else {
        out += uri[i];
      }
    }
    return out;
  }
  static unsigned char uchar(char c) { return static_cast<unsigned char>(c); }

  // KHR_lights_punctual: intensity is in candela (point, spot) or lux (directional). A surface
  // facing the light receives E = I/d^2 (or E) lux; glint's irradiance is pi * colour (with
  // inverse-square falloff for point and spot lights), so colour = glTF colour * intensity / pi,
  // one photometric unit to one glint unit. "range" is ignored: the falloff is 1/d^2 everywhere.
  void light(size_t index, const Mat4& world, const std::string& node_label) {
    const auto& l = model_.lights[index];
    const std::string element = node_label + ", " + label("light", index, l.name);
    const Vec3 position(world[3]);
    const Vec3 direction = Mat3(world) * Vec3(0, 0, -1);  // lights shine down their local -Z
    const auto& c = l.color;
    const double scale = l.intensity / kPi;
    const Json color = c.size() >= 3 ? Json::array({c[0] * scale, c[1] * scale, c[2] * scale})
                                     : Json::array({scale, scale, scale});
    if (l.range > 0) warn_once("range", element, "a light's \"range\" is ignored; its falloff is 1/d^2 everywhere");
    Json light;
    if (l.type == "point") {
      light = {{"type", "point"}, {"position", vec3(position)}, {"color", color}, {"falloff", "inverse_square"}};
    } else if (l.type == "directional") {
      light = {{"type", "directional"}, {"direction", vec3(direction)}, {"color", color}};
    } else if (l.type == "spot") {
      light = {{"type", "spot"},
               {"position", vec3(position)},
               {"direction", vec3(direction)},
               {"color", color},
               {"inner_angle", l.spot.innerConeAngle * 180 / kPi},
               {"outer_angle", l.spot.outerConeAngle * 180 / kPi},
               {"falloff", "inverse_square"}};
    } else {
      fail(element, "unknown KHR_lights_punctual type \"" + l.type + "\" (point, directional, spot)");
    }
    lights_.push_back(std::move(light));
    light_labels_.push_back(element);
  }

  const tinygltf::Model& model_;
  fs::path path_;
  std::string name_;
  std::string chosen_camera_;  // --camera: an index or a name; "" for the first
  bool camera_found_ = false, orthographic_seen_ = false;
  std::string camera_label_;
  Json film_ = {{"spp", kDefaultSpp}}, camera_;
  Json materials_ = Json::object(), shapes_ = Json::array(), lights_ = Json::array();
  std::map<int, std::string> material_keys_;
  std::vector<std::pair<std::string, std::string>> material_labels_;
  std::vector<std::string> shape_labels_, light_labels_;
  std::set<std::string> warned_;
  Bounds3 bounds_;
  std::vector<bool> holds_something_;
};

GltfScene translate_parsed(const std::function<std::shared_ptr<const tinygltf::Model>()>& parse, const fs::path& path,
                           const std::string& camera) {
  std::shared_ptr<const tinygltf::Model> model;
  try {
    model = parse();
  } catch (const std::runtime_error& e) {
    std::string message = e.what();  // "path: what went wrong"
    if (message.rfind(path.string() + ": ", 0) == 0) message.erase(0, path.string().size() + 2);
    throw SceneError({path.string(), 0}, message);
  }
  Translator translator(*model, path, camera);
  GltfScene scene;
  scene.document = translator.translate();
  scene.warnings = std::move(translator.warnings);
  scene.model = model;
  return scene;
}

}  // namespace

GltfScene translate_gltf_scene(const fs::path& path, const std::string& camera) {
  return translate_parsed([&] { return load_gltf_model(path); }, path, camera);
}

GltfScene translate_gltf_bytes(const uint8_t* data, size_t size, const fs::path& path) {
  return translate_parsed([&] { return parse_gltf_model(data, size, path.string(), path.parent_path()); }, path, "");
}

}  // namespace glint
