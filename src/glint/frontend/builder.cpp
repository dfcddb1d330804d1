#include "glint/frontend/builder.h"

#include "glint/contract/files.h"
#include "glint/contract/plugin.h"
#include "glint/contract/suggestion.h"
#include "glint/frontend/gltf_scene.h"
#include "glint/kits/shading/surface_emitter.h"
#include "glint/render/signature.h"

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>

namespace glint {
namespace {

const Schema kFilmSchema{
    "film", "film", "Image size, samples per pixel and reconstruction filter.",
    {
        {"width", ParamType::Int, 640, "Image width in pixels", Range::closed(1, 32768)},
        {"height", ParamType::Int, 480, "Image height in pixels", Range::closed(1, 32768)},
        {"spp", ParamType::Int, 1, "Samples per pixel; 1 samples each pixel centre", Range::closed(1, 1 << 20)},
        {"filter", ParamType::String, "gaussian", "Reconstruction filter", {}, {"box", "tent", "gaussian"}},
        {"seed", ParamType::Int, 0, "Seed of every random sample", Range::non_negative()},
        {"aov_depth", ParamType::Bool, false, "Write the camera-ray hit distance as channel Z"},
        {"aov_normal", ParamType::Bool, false, "Write the shading normal as N.X, N.Y, N.Z"},
        {"aov_albedo", ParamType::Bool, false, "Write the surface colour as albedo.R, .G, .B"},
    }};

const Schema kFogSchema{
    "fog", "fog",
    "POV-Ray's fog: what a ray brings blended towards a colour by the distance it travels (docs/povray_model.md "
    "section 8, \"Fog\"). \"fog\" is one layer or an array of them.",
    {
        {"color", ParamType::Color, Default::required(), "The fog's colour"},
        {"distance", ParamType::Float, Default::required(),
         "A ray this long through density 1 keeps exp(-1) of its light", Range::positive()},
        {"filter", ParamType::Float, 0.0, "Share of the light left that the colour filters", Range::closed(0, 1)},
        {"transmit", ParamType::Float, 0.0, "Least share of the light the fog leaves", Range::closed(0, 1)},
        {"type", ParamType::String, "constant",
         "constant: density 1 everywhere; ground: 1 up to offset along up, 1 / (1 + ((h - offset) / altitude)^2) above",
         {}, {"constant", "ground"}},
        {"offset", ParamType::Float, 0.0, "Ground fog: the height up to which the density is 1"},
        {"altitude", ParamType::Float, 0.0, "Ground fog: the height above offset where the density is 1/2 (0: none above)",
         Range::non_negative()},
        {"up", ParamType::Vec3, Default::vec(0, 1, 0), "Ground fog: the direction heights are measured along"},
    }};

const std::vector<std::string> kTopLevelKeys{"film",   "camera",     "integrator",    "materials", "shapes",     "lights",
                                             "background", "ambient_light", "fog",       "include", "description"};

// The largest image the renderer agrees to hold in memory.
constexpr double kMaxFilmPixels = 1 << 28;

Color read_color(const Node& n, const std::string& key, const Color& fallback) {
  if (n.json->is_null()) return fallback;
  const Json& j = *n.json;
  if (j.is_number() && std::isfinite(j.get<double>()) && j.get<double>() >= 0) return Color(j.get<double>());
  if (j.is_array() && j.size() == 3 && j[0].is_number() && j[1].is_number() && j[2].is_number()) {
    const Color c(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
    if (is_finite(c) && min_component(c) >= 0) return c;
  }
  n.fail("\"" + key + "\" must be a colour: a number >= 0 or [r, g, b]");
}

}  // namespace

const Schema& film_schema() { return kFilmSchema; }
const Schema& fog_schema() { return kFogSchema; }

Fog read_fog(const SceneDescription& d) {
  Fog fog;
  if (d.fog.json->is_null()) return fog;
  const auto layer = [&](const Node& n) {
    const Params p(kFogSchema, n, nullptr);
    FogLayer l;
    l.color = p.get_color("color");
    l.distance = p.get_float("distance");
    l.filter = p.get_float("filter");
    l.transmit = p.get_float("transmit");
    l.ground = p.get_string("type") == "ground";
    l.offset = p.get_float("offset");
    l.altitude = p.get_float("altitude");
    const Vec3 up = p.get_vec3("up");
    if (!(glm::length(up) > 0)) p.fail("up", "must not be zero");
    l.up = glm::normalize(up);
    fog.layers.push_back(l);
  };
  if (d.fog.json->is_array()) {
    for (const Json& j : *d.fog.json) layer(Node{&j, d.fog.document});
  } else {
    layer(d.fog);
  }
  return fog;
}

Color read_background(const SceneDescription& d) { return read_color(d.background, "background", Color(0.0)); }
Color read_ambient_light(const SceneDescription& d) {
  return read_color(d.ambient_light, "ambient_light", Color(1.0));
}

// Plugins nest (CSG in CSG, textures in textures) at most this deep: each level is a recursion
// here, and some (CSG) cost more than linearly in their depth.
constexpr int kMaxPluginNesting = 64;

// Embree holds geometry and rays in float and refuses rays beyond about 1.8e18; past
// kMaxCoordinate a scene is refused where it says so, not by Embree's assertion mid-render.
bool beyond_float_range(const Vec3& v) {
  return !(std::abs(v.x) <= kMaxCoordinate && std::abs(v.y) <= kMaxCoordinate && std::abs(v.z) <= kMaxCoordinate);
}

struct NestingGuard {
  int& depth;
  NestingGuard(SceneBuildContext& c, const Node& value) : depth(c.nesting_) {
    if (++depth > kMaxPluginNesting) {
      --depth;
      value.fail("shapes, materials and textures are nested more than " + std::to_string(kMaxPluginNesting) + " deep");
    }
  }
  ~NestingGuard() { --depth; }
};

std::shared_ptr<const Texture> SceneBuildContext::texture(const Node& value) {
  const Json& j = *value.json;
  if (j.is_number()) return std::make_shared<ConstantTexture>(Color(j.get<double>()));
  if (j.is_array()) return std::make_shared<ConstantTexture>(Color(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()));
  const NestingGuard guard(*this, value);
  return registry_.create<Texture>(value, this);
}

std::shared_ptr<const Material> SceneBuildContext::material(const Node& value) {
  if (value.json->is_string()) {
    const std::string name = value.json->get<std::string>();
    const auto it = materials_.find(name);
    if (it == materials_.end()) {
      std::string known;
      for (const auto& [k, m] : materials_) known += (known.empty() ? "" : ", ") + k;
      value.fail("no material named \"" + name + "\" in \"materials\"" +
                 (known.empty() ? std::string(" (there are none)") : " (known: " + known + ")"));
    }
    return it->second;
  }
  const NestingGuard guard(*this, value);
  return registry_.create<Material>(value, this);
}

std::shared_ptr<Shape> SceneBuildContext::shape(const Node& value) {
  const NestingGuard guard(*this, value);
  return registry_.create<Shape>(value, this);
}

namespace {

void describe_into(SceneDescription& d, const std::shared_ptr<const Document>& document,
                   std::vector<std::filesystem::path>& chain) {
  const Node root{&document->root(), document.get()};
  for (const auto& [key, v] : root.json->items())
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) == kTopLevelKeys.end()) {
      std::string known;
      for (const auto& k : kTopLevelKeys) known += (known.empty() ? "" : ", ") + k;
      Node{&v, document.get()}.fail("unknown top-level key \"" + key + "\"" + did_you_mean(key, kTopLevelKeys) +
                                    " (known: " + known + ")");
    }
  const Node includes = root.member("include");
  if (!includes.json->is_null()) {
    if (!includes.json->is_array()) includes.fail("\"include\" must be an array of scene file paths");
    for (const auto& entry : *includes.json) {
      const Node inc{&entry, document.get()};
      if (!entry.is_string()) inc.fail("\"include\" entries must be file paths");
      const auto path = document->base_dir() / entry.get<std::string>();
      if (const std::string problem = read_scope_problem(path); !problem.empty())
        inc.fail("cannot include " + entry.get<std::string>() + ": " + problem);
      std::error_code ec;
      const auto canonical = std::filesystem::weakly_canonical(path, ec);
      if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
        std::string cycle;
        for (const auto& c : chain) cycle += c.filename().string() + " -> ";
        inc.fail("the scene includes itself: " + cycle + canonical.filename().string());
      }
      if (chain.size() > 32) inc.fail("includes are nested more than 32 deep");
      std::shared_ptr<const Document> child;
      try {
        child = Document::parse_file(path);
      } catch (const SceneError& e) {
        if (e.where().line > 0) throw;
        inc.fail("cannot include " + entry.get<std::string>() + ": " + e.message());
      }
      chain.push_back(canonical);
      describe_into(d, child, chain);
      chain.pop_back();
      d.included.push_back(child);
    }
  }
  for (auto [key, slot] : {std::pair{"film", &d.film}, std::pair{"camera", &d.camera},
                           std::pair{"integrator", &d.integrator}, std::pair{"background", &d.background},
                           std::pair{"ambient_light", &d.ambient_light}, std::pair{"fog", &d.fog}}) {
    const Node n = root.member(key);
    if (n.json->is_null()) continue;
    if (!slot->json->is_null())  // the including file, or a later include, wins: say so
      d.warnings.push_back(n.location().str() + ": warning: this \"" + key + "\" replaces the one at " +
                           slot->location().str());
    *slot = n;
  }
  const Node materials = root.member("materials");
  if (!materials.json->is_null()) {
    if (!materials.json->is_object()) materials.fail("\"materials\" must be an object of named materials");
    for (const auto& [name, m] : materials.json->items()) {
      const Node node{&m, document.get()};
      for (const auto& [other, earlier] : d.materials)
        if (other == name)
          d.warnings.push_back(node.location().str() + ": warning: material \"" + name + "\" replaces the one at " +
                               earlier.location().str());
      d.materials.emplace_back(name, node);
    }
  }
  for (const auto& [key, list] : {std::pair{"shapes", &d.shapes}, std::pair{"lights", &d.lights}}) {
    const Node n = root.member(key);
    if (n.json->is_null()) continue;
    if (!n.json->is_array()) n.fail(std::string("\"") + key + "\" must be an array");
    for (const auto& e : *n.json) list->push_back(Node{&e, document.get()});
  }
}

}  // namespace

SceneDescription describe_json_scene(std::shared_ptr<const Document> document) {
  static const Json null_json;
  SceneDescription d;
  for (Node* n : {&d.film, &d.camera, &d.integrator, &d.background, &d.ambient_light, &d.fog})
    *n = Node{&null_json, nullptr};
  std::error_code ec;
  std::vector<std::filesystem::path> chain{std::filesystem::weakly_canonical(document->name(), ec)};
  describe_into(d, document, chain);
  if (d.camera.json->is_null()) Node{&document->root(), document.get()}.fail("the scene has no \"camera\"");
  d.document = std::move(document);
  return d;
}

FilmSettings read_film(const SceneDescription& d, const BuildOverrides& overrides) {
  static const Json empty = Json::object();
  const Node node = d.film.json->is_null() ? Node{&empty, nullptr} : d.film;
  const Params p(kFilmSchema, node, nullptr);
  FilmSettings f;
  f.width = overrides.width.value_or(p.get_int("width"));
  f.height = overrides.height.value_or(p.get_int("height"));
  f.spp = overrides.spp.value_or(p.get_int("spp"));
  const std::string filter = p.get_string("filter");
  f.filter = filter == "box" ? PixelFilter::Box : filter == "tent" ? PixelFilter::Tent : PixelFilter::Gaussian;
  f.aov_depth = p.get_bool("aov_depth");
  f.aov_normal = p.get_bool("aov_normal");
  f.aov_albedo = p.get_bool("aov_albedo");
  if (double(f.width) * f.height > kMaxFilmPixels)
    node.fail("a film of " + std::to_string(f.width) + "x" + std::to_string(f.height) +
              " pixels is larger than glint renders (at most 2^28 pixels)");
  f.seed = overrides.seed.value_or(uint64_t(p.get_int("seed")));
  return f;
}

namespace {

// The same warning about many elements of one file (a glTF's primitives, each with its own
// degenerate triangles) is one line: its numbers summed where it holds one, and where it was.
std::vector<std::string> summarize_warnings(const std::vector<std::string>& warnings) {
  static const std::string kMark = ": warning: ";
  struct Group {
    std::string first, location, message;
    int count = 0;
    long long sum = 0;
    int numbers = 0;
  };
  std::vector<Group> groups;
  std::map<std::string, size_t> index;
  for (const std::string& w : warnings) {
    const size_t mark = w.find(kMark);
    if (mark == std::string::npos) {
      groups.push_back({w, "", "", 1});
      continue;
    }
    const std::string location = w.substr(0, mark), message = w.substr(mark + kMark.size());
    std::string shape;  // the message with its numbers taken out
    long long number = 0;
    int numbers = 0;
    for (size_t i = 0; i < message.size();) {
      if (std::isdigit(static_cast<unsigned char>(message[i]))) {
        size_t j = i;
        while (j < message.size() && std::isdigit(static_cast<unsigned char>(message[j]))) ++j;
        number = std::stoll(message.substr(i, std::min<size_t>(j - i, 15)));
        ++numbers;
        shape += '#';
        i = j;
      } else {
        shape += message[i++];
      }
    }
    const std::string key = location.substr(0, location.find(" (")) + '\n' + shape;
    const auto [it, fresh] = index.emplace(key, groups.size());
    if (fresh) groups.push_back({w, location, message, 0, 0, numbers});
    Group& g = groups[it->second];
    ++g.count;
    g.sum += number;
  }
  std::vector<std::string> out;
  for (const Group& g : groups) {
    if (g.count == 1) {
      out.push_back(g.first);
      continue;
    }
    std::string message = g.message;
    if (g.numbers == 1) {
      const size_t i = message.find_first_of("0123456789");
      const size_t j = message.find_first_not_of("0123456789", i);
      message.replace(i, (j == std::string::npos ? message.size() : j) - i, std::to_string(g.sum));
    }
    const size_t open = g.location.find(" (");
    const std::string file = g.location.substr(0, open);
    const std::string first = open == std::string::npos ? "" : ", the first at" + g.location.substr(open);
    out.push_back(file + kMark + message + (g.numbers == 1 ? " in all" : "") + ", in " + std::to_string(g.count) +
                  " places" + first);
  }
  return out;
}

}  // namespace

std::unique_ptr<Scene> build_scene(const SceneDescription& d, const Registry& registry,
                                   const BuildOverrides& overrides, std::vector<std::string>* warnings) {
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const auto start = Clock::now();
  auto scene = std::make_unique<Scene>();
  scene->source = d.document->name();
  scene->film = read_film(d, overrides);
  scene->ambient_light = read_ambient_light(d);
  scene->fog = read_fog(d);

  SceneBuildContext context(registry, scene->film);
  if (d.background.json->is_object()) scene->background_texture = context.texture(d.background);
  else scene->background = read_background(d);
  for (const auto& [name, node] : d.materials) {
    auto m = registry.create<Material>(node, &context);
    context.add_material(name, m);
    scene->materials[name] = m;
  }
  auto camera = registry.create<Camera>(d.camera, &context);
  if (beyond_float_range(camera->position()))
    d.camera.fail("the camera lies beyond " + std::string(kMaxCoordinateText) + " from the origin, further than " +
                  "rays in float (Embree's) can start");
  context.set_camera(camera.get());
  scene->set_camera(std::move(camera));

  const std::string fallback = default_integrator(registry);
  if (d.integrator.json->is_null() && fallback.empty())
    Node{&d.document->root(), d.document.get()}.fail("the scene names no \"integrator\" and no plugin provides one");
  const Json cheapest_node = {{"type", fallback}};
  const Node integrator = d.integrator.json->is_null() ? Node{&cheapest_node, nullptr} : d.integrator;
  auto integrator_object = registry.create<Integrator>(integrator, &context);
  scene->set_integrator(integrator_object);

  std::vector<std::shared_ptr<Light>> emitters;
  for (const Node& n : d.shapes) {
    auto shape = context.shape(n);
    if (const Bounds3 b = shape->bounds(); !b.empty() && (beyond_float_range(b.lo) || beyond_float_range(b.hi)))
      n.fail("the shape reaches beyond " + std::string(kMaxCoordinateText) + " from the origin, further than " +
             "Embree's float geometry holds");
    if (!shape->material() && !shape->has_part_materials())
      context.warn(n.location(), "shape has no \"material\"; it renders black");
    // A shape of an emitting material is an area light too, where it can be sampled by area.
    if (shape->material() && shape->material()->emits()) {
      if (!shape->has_motion() && shape->prepare_surface_sampling())
        emitters.push_back(std::make_shared<SurfaceEmitter>(*shape));
      else
        context.warn(n.location(), "rays see this shape's emission, but it lights nothing by light sampling: only "
                                   "meshes at rest are sampled by area");
    }
    scene->add_shape(std::move(shape));
  }
  for (const Node& n : d.lights) scene->add_light(registry.create<Light>(n, &context));
  for (auto& emitter : emitters) scene->add_light(std::move(emitter));
  if (scene->lights().empty()) context.warn(d.camera.location(), "the scene has no lights");

  scene->load_times.build = seconds_since(start);
  const auto bvh_start = Clock::now();
  scene->finalize();
  scene->load_times.bvh = seconds_since(bvh_start);
  const SourceLocation integrator_at =
      integrator.document ? integrator.location() : SourceLocation{d.document->name(), 0};
  const auto prepass_start = Clock::now();
  const RayCounts rays_before = ray_counts();
  integrator_object->prepare(*scene, context);
  scene->load_times.prepass = seconds_since(prepass_start);
  scene->load_times.prepass_rays = ray_counts() - rays_before;
  // One warning when the chosen method lacks paths the scene has (Whitted on a caustic scene).
  const TransportSignature signature = transport_signature(*scene);
  const std::string missed = missing_paths(signature, integrator_object->transport());
  if (!missed.empty()) {
    const std::string name = integrator_object->plugin_name();
    std::string others;
    const Registry::Entry* cheapest = cheapest_integrator(registry, signature.features);
    for (const std::string& other : {std::string("auto"), cheapest ? cheapest->schema.name : std::string("auto")})
      if (other != name && others.find("\"" + other + "\"") == std::string::npos) others += (others.empty() ? "\"" : " or \"") + other + "\"";
    context.warn(integrator_at, name + " misses " + missed + (others.empty() ? "" : "; try " + others));
  }
  // FNV-1a over the canonical text of every document: equal for equal scenes, whatever the
  // formatting of the files, different after any --set.
  uint64_t hash = 0xcbf29ce484222325ULL;
  auto mix = [&](const Document& doc) {
    for (unsigned char c : doc.root().dump()) hash = (hash ^ c) * 0x100000001b3ULL;
    scene->inputs.push_back(doc.name());
  };
  mix(*d.document);
  for (const auto& doc : d.included) mix(*doc);
  // And the bytes of every file the scene's plugins read (meshes, textures): parts rendered
  // before a mesh changed do not merge with parts rendered after.
  for (const auto& input : context.inputs()) {
    std::string bytes;
    try {
      bytes = read_whole_file(input, kMaxDataFileBytes);
    } catch (const std::exception&) {
      bytes = "unreadable";
    }
    for (unsigned char c : input.string() + '\0' + bytes) hash = (hash ^ c) * 0x100000001b3ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  scene->hash = hex;
  scene->inputs.insert(scene->inputs.end(), context.inputs().begin(), context.inputs().end());
  if (warnings) *warnings = summarize_warnings(context.warnings());
  return scene;
}

namespace {

// What a scene may read: its own folder tree, and for a .pov file POV-Ray's include folders.
std::vector<std::filesystem::path> scene_read_roots(const std::filesystem::path& file, const SceneReadOptions& options) {
  std::vector<std::filesystem::path> roots{file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path()};
  roots.insert(roots.end(), options.allow_paths.begin(), options.allow_paths.end());
  if (const char* env = std::getenv("GLINT_ALLOW_PATH"); env && *env) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');)
      if (!dir.empty()) roots.emplace_back(dir);
  }
  if (is_pov_path(file)) {
    roots.insert(roots.end(), options.pov.include_dirs.begin(), options.pov.include_dirs.end());
    for (const auto& dir : standard_pov_read_roots()) roots.push_back(dir);
  }
  return roots;
}

}  // namespace

SceneFile read_scene_file(const std::filesystem::path& file, const SceneReadOptions& options) {
  const ReadScope scope(scene_read_roots(file, options));
  SceneFile out;
  std::shared_ptr<Document> document;
  std::vector<std::string> assignments = options.assignments;
  if (is_pov_path(file)) {
    PovImportOptions pov = options.pov;
    // clock=VALUE is POV-Ray's clock, read while the scene runs; the rest go to the document.
    std::vector<std::string> rest;
    for (const auto& a : assignments) {
      if (a.rfind("clock=", 0) != 0) {
        rest.push_back(a);
        continue;
      }
      char* end = nullptr;
      pov.clock = std::strtod(a.c_str() + 6, &end);
      if (end == a.c_str() + 6 || *end || !std::isfinite(pov.clock))
        throw SceneError({file.string(), 0}, "--set " + a + ": the clock must be a number");
    }
    assignments = std::move(rest);
    PovScene scene = translate_pov_scene(file, pov);
    document = scene.document;
    out.warnings = std::move(scene.warnings);
    out.inputs = std::move(scene.inputs);
  } else if (is_gltf_path(file)) {
    GltfScene gltf = translate_gltf_scene(file, options.camera);
    document = gltf.document;
    out.warnings = std::move(gltf.warnings);
    out.model = std::move(gltf.model);
  } else {
    document = Document::parse_file(file);
  }
  if (!options.camera.empty() && !is_gltf_path(file))
    out.warnings.push_back(file.string() + ": warning: --camera chooses among a glTF file's cameras; this scene has "
                                           "one, which it keeps");
  for (const auto& a : assignments) document->apply_override(a);
  out.description = describe_json_scene(std::move(document));
  out.warnings.insert(out.warnings.end(), out.description.warnings.begin(), out.description.warnings.end());
  return out;
}

std::unique_ptr<Scene> load_scene(const std::filesystem::path& file, const Registry& registry,
                                  const SceneReadOptions& options,
                                  const BuildOverrides& overrides, std::vector<std::string>* warnings) {
  const ReadScope scope(scene_read_roots(file, options));
  const auto start = std::chrono::steady_clock::now();
  const SceneFile parsed = read_scene_file(file, options);  // holds a glTF model while its meshes build
  const double parse = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto scene = build_scene(parsed.description, registry, overrides, warnings);
  scene->load_times.parse = parse;
  // A .pov file's includes are inputs too (--resume redoes the image when one changes).
  for (const auto& input : parsed.inputs)
    if (std::find(scene->inputs.begin(), scene->inputs.end(), input) == scene->inputs.end())
      scene->inputs.push_back(input);
  if (warnings) warnings->insert(warnings->begin(), parsed.warnings.begin(), parsed.warnings.end());
  return scene;
}

std::string default_integrator(const Registry& registry) {
  const auto by_cost = integrators_by_cost(registry);
  return by_cost.empty() ? std::string() : by_cost.front()->schema.name;
}

}  // namespace glint
