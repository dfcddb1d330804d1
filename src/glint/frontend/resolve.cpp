#include "glint/frontend/resolve.h"

#include "glint/contract/plugin.h"

namespace glint {
namespace {

const char* filter_name(PixelFilter f) {
  switch (f) {
    case PixelFilter::Box: return "box";
    case PixelFilter::Tent: return "tent";
    case PixelFilter::Gaussian: return "gaussian";
  }
  return "";
}

Json resolve_node(const Registry& registry, PluginKind kind, const Node& node);

// A parameter that holds plugin objects: constant colours stay as written, names of scene
// materials stay names, objects resolve by their own schema.
Json resolve_nested(const Registry& registry, const ParamSpec& spec, const Node& v) {
  switch (spec.type) {
    case ParamType::Texture:
      return v.json->is_object() ? resolve_node(registry, PluginKind::Texture, v) : *v.json;
    case ParamType::Material:
      return v.json->is_string() ? *v.json : resolve_node(registry, PluginKind::Material, v);
    case ParamType::Shape: return resolve_node(registry, PluginKind::Shape, v);
    case ParamType::Shapes: {
      Json list = Json::array();
      for (const auto& e : *v.json) list.push_back(resolve_node(registry, PluginKind::Shape, Node{&e, v.document}));
      return list;
    }
    default: return *v.json;
  }
}

Json resolve_node(const Registry& registry, PluginKind kind, const Node& node) {
  const std::string kind_name(to_string(kind));
  if (!node.json->is_object()) node.fail("a " + kind_name + " is an object with a \"type\"");
  const Node type = node.member("type");
  if (!type.json->is_string()) node.fail("the " + kind_name + " needs a \"type\" string");
  const Registry::Entry* entry = registry.find(kind, type.json->get<std::string>());
  if (!entry) type.fail("unknown " + kind_name + " type \"" + type.json->get<std::string>() + "\"");
  const Params params(entry->schema, node, nullptr);
  Json out = params.resolved([&](const ParamSpec& spec, const Node& v) { return resolve_nested(registry, spec, v); });
  out["type"] = entry->schema.name;
  return out;
}

}  // namespace

Json resolve_scene(const SceneDescription& d, const Registry& registry, const BuildOverrides& overrides) {
  const FilmSettings f = read_film(d, overrides);
  Json out;
  out["film"] = {{"width", f.width},         {"height", f.height},         {"spp", f.spp},
                 {"seed", f.seed},           {"filter", filter_name(f.filter)}, {"aov_depth", f.aov_depth},
                 {"aov_normal", f.aov_normal}, {"aov_albedo", f.aov_albedo}};
  out["camera"] = resolve_node(registry, PluginKind::Camera, d.camera);
  const Json fallback = {{"type", default_integrator(registry)}};
  out["integrator"] = resolve_node(registry, PluginKind::Integrator,
                                   d.integrator.json->is_null() ? Node{&fallback, nullptr} : d.integrator);
  out["materials"] = Json::object();
  for (const auto& [name, node] : d.materials) out["materials"][name] = resolve_node(registry, PluginKind::Material, node);
  out["shapes"] = Json::array();
  for (const Node& n : d.shapes) out["shapes"].push_back(resolve_node(registry, PluginKind::Shape, n));
  out["lights"] = Json::array();
  for (const Node& n : d.lights) out["lights"].push_back(resolve_node(registry, PluginKind::Light, n));
  if (d.background.json->is_object()) {
    out["background"] = resolve_node(registry, PluginKind::Texture, d.background);
  } else {
    const Color background = read_background(d);
    out["background"] = {background.x, background.y, background.z};
  }
  const Color ambient = read_ambient_light(d);
  out["ambient_light"] = {ambient.x, ambient.y, ambient.z};
  if (!d.fog.json->is_null()) {
    out["fog"] = Json::array();
    for (const FogLayer& l : read_fog(d).layers)
      out["fog"].push_back({{"color", {l.color.x, l.color.y, l.color.z}}, {"distance", l.distance}, {"filter", l.filter},
                            {"transmit", l.transmit}, {"type", l.ground ? "ground" : "constant"}, {"offset", l.offset},
                            {"altitude", l.altitude}, {"up", {l.up.x, l.up.y, l.up.z}}});
  }
  return out;
}

}  // namespace glint
