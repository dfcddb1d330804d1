// Plugin parameters. Each plugin declares its parameters once, in a Schema (name, type, default,
// range, one line of doc). That declaration validates the scene (unknown keys, wrong types, values
// out of range and missing required values are errors naming file, line and key), answers
// `glint plugins --describe NAME`, and writes the plugin reference.
#pragma once

#include "glint/contract/document.h"
#include "glint/math/color_map.h"
#include "glint/math/math.h"
#include "glint/math/transform.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

class Texture;
class Material;
class Shape;
class BuildContext;

enum class ParamType {
  Float,
  Int,
  Bool,
  String,     // with optional choices
  Vec3,
  Color,      // a number (grey) or [r, g, b]
  Floats,     // array of numbers
  Ints,       // array of integers
  Transform,  // list of {"translate"|"scale"|"rotate"|"matrix": ...}, applied in order written
  Texture,    // a colour, or a texture object {"type": ...}
  Material,   // the name of a scene material, or an inline material object
  Path,       // a file path, relative to the scene file
  Shape,      // a shape object {"type": ...}, e.g. what an instance places
  Shapes,     // an array of shape objects, e.g. the operands of a CSG
  Transforms, // an array of transforms
  ColorMap,   // an array of [value, colour or texture] stops, values in [0, 1] and non-decreasing
  Textures,   // a non-empty array of colours or texture objects, e.g. what an average blends
};

std::string_view to_string(ParamType type);

// The largest coordinate (or length, or size) a scene may hold: Embree traces rays in float and
// refuses origins past 1.8e18, and a value past this overflows float when squared.
inline constexpr double kMaxCoordinate = 1e18;
inline constexpr const char* kMaxCoordinateText = "1e18";

struct Range {
  double lo = -kInfinity, hi = kInfinity;
  bool lo_open = false, hi_open = false;

  static Range positive() { return {0, kInfinity, true, false}; }
  static Range non_negative() { return {0, kInfinity, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range at_least(double lo) { return {lo, kInfinity, false, false}; }
  bool contains(double v) const;
  bool unbounded() const { return lo == -kInfinity && hi == kInfinity; }
  std::string describe() const;  // "> 0", "in [0, 1]"
};

// How a parameter may be left out.
struct Default {
  enum class Kind { Value, Required, None } kind = Kind::None;
  Json value;

  Default(Json v) : kind(Kind::Value), value(std::move(v)) {}
  Default(double v) : Default(Json(v)) {}
  Default(int v) : Default(Json(v)) {}
  Default(bool v) : Default(Json(v)) {}
  Default(const char* v) : Default(Json(v)) {}
  static Default required() { return Default(Kind::Required); }
  static Default none() { return Default(Kind::None); }  // optional, no default value
  static Default vec(double x, double y, double z) { return Default(Json::array({x, y, z})); }

 private:
  explicit Default(Kind k) : kind(k) {}
};

struct ParamSpec {
  std::string name;
  ParamType type;
  Default fallback;
  std::string doc;
  Range range = {};
  std::vector<std::string> choices = {};
};

// What an integrator renders and what it costs, declared in its schema: the auto integrator takes
// the cheapest one whose transport holds the scene's signature, and the builder warns when the
// chosen one lacks a feature the scene has. Empty for every other kind, and for integrators that
// choose a method themselves (auto).
const char* transport_feature_name(unsigned bit);  // contract/integrator.h

struct Coverage {
  unsigned transport = 0;  // Transport bits (contract/integrator.h)
  double cost = 0;         // relative; auto tries integrators in increasing cost
  std::string method = {};  // how it renders, when the name does not say: "whitted + caustic photons"
};

struct Schema {
  std::string kind;  // "camera", "shape", ...
  std::string name;  // the "type" a scene writes
  std::string doc;
  std::vector<ParamSpec> params;
  Coverage coverage = {};

  const ParamSpec* find(std::string_view name) const;
  std::string describe() const;  // plain text for --describe
  std::string markdown() const;  // for the plugin reference
  // Everything above as data, for tools (`glint plugins --json`): names, types, defaults, ranges,
  // choices, docs and an integrator's coverage.
  Json to_json() const;
};

// Appends parameters several plugins share (declared once, e.g. a ray tree's limits) to a list.
std::vector<ParamSpec> with(std::vector<ParamSpec> own, const std::vector<ParamSpec>& shared);

class Params {
 public:
  // Validates every key of node against the schema; throws SceneError on the first problem.
  Params(const Schema& schema, Node node, BuildContext* context);

  double get_float(std::string_view name) const;
  int get_int(std::string_view name) const;
  bool get_bool(std::string_view name) const;
  std::string get_string(std::string_view name) const;
  Vec3 get_vec3(std::string_view name) const;
  Color get_color(std::string_view name) const;
  std::vector<double> get_floats(std::string_view name) const;
  std::vector<int64_t> get_ints(std::string_view name) const;
  Transform get_transform(std::string_view name) const;
  std::filesystem::path get_path(std::string_view name) const;
  // A constant colour becomes a constant texture, so materials read every colour one way.
  std::shared_ptr<const Texture> get_texture(std::string_view name) const;
  std::shared_ptr<const Material> get_material(std::string_view name) const;
  std::shared_ptr<Shape> get_shape(std::string_view name) const;
  std::vector<std::shared_ptr<Shape>> get_shapes(std::string_view name) const;
  std::vector<std::shared_ptr<const Texture>> get_textures(std::string_view name) const;
  std::vector<Transform> get_transforms(std::string_view name) const;
  ColorMap get_color_map(std::string_view name) const;  // a texture stop's colour reads 0
  // The stops that are textures, null where a stop is a colour; empty when none is.
  std::vector<std::shared_ptr<const Texture>> get_color_map_textures(std::string_view name) const;

  bool has(std::string_view name) const;  // written in the scene (not defaulted)
  // Every parameter as written or defaulted (optional ones left unwritten are left out), in
  // canonical form: transforms as 16 numbers row by row, paths absolute. Plugin objects that
  // parameters hold (textures, materials, shapes) go through `nested`, which the caller resolves.
  Json resolved(const std::function<Json(const ParamSpec&, const Node&)>& nested) const;
  SourceLocation location(std::string_view name) const;
  // Where element `index` of an array parameter was written, e.g. one operand of a CSG.
  SourceLocation location(std::string_view name, size_t index) const;
  SourceLocation location() const { return node_.location(); }
  [[noreturn]] void fail(std::string_view name, const std::string& message) const;
  const Schema& schema() const { return schema_; }
  BuildContext* context() const { return context_; }

 private:
  const ParamSpec& spec(std::string_view name) const;
  Node value(std::string_view name) const;  // the written value, or a node on the default
  void validate(const ParamSpec& spec, const Node& v) const;
  void validate_color_map(const std::string& key, const Node& v) const;

  const Schema& schema_;
  Node node_;
  BuildContext* context_;
};

// Converts the JSON transform forms; throws SceneError at the offending entry.
Transform parse_transform(const Node& node);

}  // namespace glint
