#include "glint/contract/plugin.h"
#include "glint/contract/suggestion.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace glint {

std::string_view to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::Camera: return "camera";
    case PluginKind::Shape: return "shape";
    case PluginKind::Material: return "material";
    case PluginKind::Texture: return "texture";
    case PluginKind::Light: return "light";
    case PluginKind::Integrator: return "integrator";
  }
  return "?";
}

const char* transport_feature_name(unsigned bit) {
  switch (bit) {
    case kTransportDeltaLights: return "delta_lights";
    case kTransportAreaLights: return "area_lights";
    case kTransportGlossy: return "glossy";
    case kTransportLens: return "lens";
    case kTransportMotion: return "motion";
    case kTransportCaustics: return "caustics";
    case kTransportInterreflection: return "interreflection";
    case kTransportEnvironment: return "environment";
  }
  return "";
}

void Registry::add_entry(PluginKind kind, Schema schema, Factory factory) {
  schema.kind = std::string(to_string(kind));
  const auto key = std::make_pair(kind, schema.name);
  if (entries_.count(key)) return;  // an earlier folder in the search path wins
  entries_.emplace(key, Entry{kind, std::move(schema), std::move(factory), loading_});
}

const Registry::Entry* Registry::find(PluginKind kind, const std::string& name) const {
  const auto it = entries_.find({kind, name});
  return it == entries_.end() ? nullptr : &it->second;
}

std::vector<const Registry::Entry*> Registry::entries() const {
  std::vector<const Entry*> out;
  for (const auto& [key, e] : entries_) out.push_back(&e);
  return out;
}

std::unique_ptr<Object> Registry::create_object(PluginKind kind, const Node& node, BuildContext* context) const {
  const std::string kind_name(to_string(kind));
  if (!node.json->is_object()) node.fail("a " + kind_name + " is an object with a \"type\"");
  const Node type = node.member("type");
  if (!type.json->is_string()) node.fail("the " + kind_name + " needs a \"type\" string");
  const std::string name = type.json->get<std::string>();
  const Entry* entry = find(kind, name);
  if (!entry) {
    for (const auto& [key, e] : entries_)
      if (key.second == name)
        type.fail("\"" + name + "\" is a " + std::string(to_string(key.first)) + ", not a " + kind_name);
    std::string known;
    std::vector<std::string> names;
    for (const auto& [key, e] : entries_)
      if (key.first == kind) {
        known += (known.empty() ? "" : ", ") + key.second;
        names.push_back(key.second);
      }
    std::string message =
        "unknown " + kind_name + " type \"" + name + "\"" + did_you_mean(name, names) + " (known: " + known + ")";
    for (const auto& err : load_errors_) message += "\n  note: " + err;
    type.fail(message);
  }
  const Params params(entry->schema, node, context);
  try {
    auto object = entry->create(params);
    object->set_plugin(name, entry->library);
    return object;
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    node.fail(kind_name + " \"" + name + "\" (" + entry->library + "): " + e.what());
  }
}

std::string Registry::load_library(const std::filesystem::path& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) return path.string() + ": cannot load: " + dlerror();
  using AbiFn = int (*)();
  using RegisterFn = void (*)(Registry&);
  const auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "glint_plugin_abi_version"));
  const auto reg = reinterpret_cast<RegisterFn>(dlsym(handle, "glint_register_plugin"));
  if (!abi || !reg) {
    dlclose(handle);
    return path.string() + ": not a glint plugin (it exports no glint_plugin_abi_version)";
  }
  if (const int v = abi(); v != kPluginAbiVersion) {
    dlclose(handle);
    return path.string() + ": built for plugin ABI " + std::to_string(v) + ", but this glint has ABI " +
           std::to_string(kPluginAbiVersion) + "; rebuild the plugin";
  }
  loading_ = path.string();
  try {
    reg(*this);
  } catch (const std::exception& e) {
    loading_ = "built-in";
    return path.string() + ": registering failed: " + e.what();
  }
  loading_ = "built-in";
  return "";  // the handle stays open: the factories live in it
}

void Registry::load_directories(const std::vector<std::filesystem::path>& dirs) {
  std::size_t found = 0;
  for (const auto& dir : dirs) {
    searched_.push_back(dir);
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
      if (entry.path().extension() == ".so") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    found += files.size();
    for (const auto& f : files)
      if (std::string err = load_library(f); !err.empty()) load_errors_.push_back(err);
  }
  if (found == 0 && !dirs.empty()) {
    // An install without its plugins folder would otherwise fail later with "(known: )".
    std::string where;
    for (const auto& dir : dirs) where += (where.empty() ? "" : ", ") + dir.string();
    load_errors_.push_back("folders hold no plugin files (*.so): " + where +
                           "; name one with --plugin-path or GLINT_PLUGIN_PATH");
  }
}

namespace {
std::filesystem::path library_directory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&library_directory), &info) && info.dli_fname)
    return std::filesystem::canonical(info.dli_fname).parent_path();
  return std::filesystem::current_path();
}
}  // namespace

std::vector<std::filesystem::path> plugin_search_path(const std::vector<std::string>& extra) {
  std::vector<std::filesystem::path> dirs(extra.begin(), extra.end());
  if (const char* env = std::getenv("GLINT_PLUGIN_PATH")) {
    std::stringstream s(env);
    std::string dir;
    while (std::getline(s, dir, ':'))
      if (!dir.empty()) dirs.emplace_back(dir);
  }
  dirs.push_back(module_directory() / "plugins");
  return dirs;
}

std::filesystem::path module_directory() { return library_directory() / "glint"; }

std::filesystem::path data_directory() { return library_directory().parent_path() / "share" / "glint"; }

}  // namespace glint
