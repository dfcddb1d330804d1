#include "glint/contract/params.h"
#include "glint/contract/files.h"

#include "glint/contract/build_context.h"
#include "glint/contract/suggestion.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace glint {
namespace {

std::string format_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that reads back exactly
  return std::string(buf, r.ptr);
}

// What a JSON value is, for "must be X, not Y" messages.
std::string describe_value(const Json& j) {
  if (j.is_string()) return "string \"" + j.get<std::string>() + "\"";
  if (j.is_number_float() && std::isfinite(j.get<double>()) && j.get<double>() == std::floor(j.get<double>()) &&
      std::abs(j.get<double>()) < 1e15)
    return format_number(j.get<double>()) + ".0";  // written with a fraction: not an integer in JSON
  if (j.is_number()) return format_number(j.get<double>());
  if (j.is_array()) return "an array of " + std::to_string(j.size());
  if (j.is_object()) return "an object";
  return j.type_name();
}

bool is_number(const Json& j) { return j.is_number(); }

double number(const Node& n) { return n.json->get<double>(); }

void require_finite(const Node& n, std::string_view key) {
  const double v = number(n);
  if (!std::isfinite(v)) n.fail("\"" + std::string(key) + "\" must be a finite number");
}

}  // namespace

std::string_view to_string(ParamType type) {
  switch (type) {
    case ParamType::Float: return "float";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::String: return "string";
    case ParamType::Vec3: return "vec3";
    case ParamType::Color: return "color";
    case ParamType::Floats: return "float[]";
    case ParamType::Ints: return "int[]";
    case ParamType::Transform: return "transform";
    case ParamType::Texture: return "color|texture";
    case ParamType::Material: return "material";
    case ParamType::Path: return "path";
    case ParamType::Shape: return "shape";
    case ParamType::Shapes: return "shape[]";
    case ParamType::Transforms: return "transform[]";
    case ParamType::ColorMap: return "color_map";
    case ParamType::Textures: return "(color|texture)[]";
  }
  return "?";
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  if (hi == kInfinity) return (lo_open ? "> " : ">= ") + format_number(lo);
  if (lo == -kInfinity) return (hi_open ? "< " : "<= ") + format_number(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
         (hi_open ? ")" : "]");
}

const ParamSpec* Schema::find(std::string_view name) const {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

namespace {
std::string default_text(const ParamSpec& p) {
  switch (p.fallback.kind) {
    case Default::Kind::Required: return "required";
    case Default::Kind::None: return "optional";
    case Default::Kind::Value: return p.fallback.value.dump();
  }
  return "";
}
std::string constraint_text(const ParamSpec& p) {
  std::string s;
  if (!p.range.unbounded()) s = p.range.describe();
  if (!p.choices.empty()) {
    s += "one of";
    for (size_t i = 0; i < p.choices.size(); ++i) s += (i ? ", " : " ") + p.choices[i];
  }
  return s;
}
}  // namespace

std::string Schema::describe() const {
  std::ostringstream out;
  out << kind << " \"" << name << "\": " << doc << "\n";
  for (const auto& p : params) {
    out << "  " << p.name << " (" << to_string(p.type) << ", " << default_text(p);
    if (const auto c = constraint_text(p); !c.empty()) out << ", " << c;
    out << ")\n      " << p.doc << "\n";
  }
  return out.str();
}

std::vector<ParamSpec> with(std::vector<ParamSpec> own, const std::vector<ParamSpec>& shared) {
  own.insert(own.end(), shared.begin(), shared.end());
  return own;
}

Json Schema::to_json() const {
  Json out = {{"kind", kind}, {"name", name}, {"doc", doc}, {"params", Json::array()}};
  for (const auto& p : params) {
    Json j = {{"name", p.name}, {"type", std::string(to_string(p.type))}, {"doc", p.doc}};
    if (p.fallback.kind == Default::Kind::Value) j["default"] = p.fallback.value;
    j["required"] = p.fallback.kind == Default::Kind::Required;
    // Infinite bounds stay out: JSON has no infinity.
    if (p.range.lo != -kInfinity) j["min"] = {{"value", p.range.lo}, {"open", p.range.lo_open}};
    if (p.range.hi != kInfinity) j["max"] = {{"value", p.range.hi}, {"open", p.range.hi_open}};
    if (!p.choices.empty()) j["choices"] = p.choices;
    out["params"].push_back(std::move(j));
  }
  if (coverage.transport) {
    Json features = Json::array();
    for (unsigned bit = 1; bit; bit <<= 1)
      if (coverage.transport & bit) features.push_back(transport_feature_name(bit));
    out["coverage"] = {{"transport", features}, {"cost", coverage.cost}, {"method", coverage.method}};
  }
  return out;
}

std::string Schema::markdown() const {
  std::ostringstream out;
  out << "### " << kind << " `" << name << "`\n\n" << doc << "\n\n";
  out << "| parameter | type | default | constraint | description |\n|---|---|---|---|---|\n";
  for (const auto& p : params)
    out << "| `" << p.name << "` | " << to_string(p.type) << " | `" << default_text(p) << "` | "
        << constraint_text(p) << " | " << p.doc << " |\n";
  out << "\n";
  return out.str();
}

Params::Params(const Schema& schema, Node node, BuildContext* context)
    : schema_(schema), node_(node), context_(context) {
  if (!node.json->is_object()) node.fail(schema.kind + " \"" + schema.name + "\" must be a JSON object");
  for (const auto& [key, v] : node.json->items()) {
    if (key == "type") continue;
    if (!schema.find(key)) {
      std::vector<std::string> names;
      for (const auto& p : schema.params) names.push_back(p.name);
      Node{&v, node.document}.fail("unknown parameter \"" + key + "\" for " + schema.kind + " \"" +
                                   schema.name + "\"" + did_you_mean(key, names));
    }
  }
  for (const auto& p : schema.params) {
    const Node v = node.member(p.name);
    if (v.json->is_null()) {
      if (p.fallback.kind == Default::Kind::Required)
        node.fail(schema.kind + " \"" + schema.name + "\" needs parameter \"" + p.name + "\" (" +
                  p.doc + ")");
      continue;
    }
    validate(p, v);
  }
}

void Params::validate(const ParamSpec& p, const Node& v) const {
  const Json& j = *v.json;
  const std::string key = "\"" + p.name + "\"";
  auto type_error = [&](const std::string& expected) {
    v.fail(key + " must be " + expected + ", not " + describe_value(j));
  };
  auto check_range = [&](const Node& n) {
    require_finite(n, p.name);
    if (!p.range.contains(number(n)))
      n.fail(key + " must be " + p.range.describe() + ", not " + format_number(number(n)));
  };
  auto check_numbers = [&](size_t count, const std::string& what) {
    if (!j.is_array() || (count && j.size() != count)) type_error(what);
    for (const auto& e : j) {
      if (!is_number(e)) type_error(what);
      check_range(Node{&e, v.document});
      // Embree traces in float: a coordinate past its range cannot be intersected.
      if (std::abs(e.get<double>()) > kMaxCoordinate)
        Node{&e, v.document}.fail(key + " has " + format_number(e.get<double>()) +
                                  ", beyond the coordinates glint can trace (magnitude up to " + kMaxCoordinateText + ")");
    }
  };
  switch (p.type) {
    case ParamType::Float:
      if (!j.is_number()) type_error("a number");
      check_range(v);
      // A length, a size or an intensity past this overflows float when squared.
      if (std::abs(j.get<double>()) > kMaxCoordinate)
        v.fail(key + " has " + format_number(j.get<double>()) + ", beyond the magnitudes glint can trace (up to " +
               kMaxCoordinateText + ")");
      break;
    case ParamType::Int:
      if (!j.is_number_integer()) type_error("an integer");
      check_range(v);
      break;
    case ParamType::Bool:
      if (!j.is_boolean()) type_error("true or false");
      break;
    case ParamType::String:
    case ParamType::Path:
      if (!j.is_string()) type_error("a string");
      if (!p.choices.empty() &&
          std::find(p.choices.begin(), p.choices.end(), j.get<std::string>()) == p.choices.end())
        v.fail(key + " must be one of " + constraint_text(p).substr(7) + ", not \"" +
               j.get<std::string>() + "\"");
      break;
    case ParamType::Vec3: check_numbers(3, "an array of 3 numbers"); break;
    case ParamType::Color:
      if (j.is_number()) check_range(v);
      else check_numbers(3, "a number or an array of 3 numbers [r, g, b]");
      break;
    case ParamType::Texture:
      if (j.is_number()) check_range(v);
      else if (j.is_array()) check_numbers(3, "a number, [r, g, b] or a texture object");
      else if (!j.is_object()) type_error("a number, [r, g, b] or a texture object");
      break;
    case ParamType::Floats: check_numbers(0, "an array of numbers"); break;
    case ParamType::Ints:
      if (!j.is_array()) type_error("an array of integers");
      for (const auto& e : j) {
        if (!e.is_number_integer()) type_error("an array of integers");
        check_range(Node{&e, v.document});
      }
      break;
    case ParamType::Transform: parse_transform(v); break;
    case ParamType::Material:
      if (!j.is_string() && !j.is_object()) type_error("a material name or a material object");
      break;
    case ParamType::Shape:
      if (!j.is_object()) type_error("a shape object {\"type\": ...}");
      break;
    case ParamType::Shapes:
      if (!j.is_array() || j.empty()) type_error("a non-empty array of shape objects");
      for (const auto& e : j)
        if (!e.is_object()) Node{&e, v.document}.fail(key + " must hold shape objects {\"type\": ...}");
      break;
    case ParamType::Textures:
      if (!j.is_array() || j.empty()) type_error("a non-empty array of colours or texture objects");
      for (const auto& e : j) {
        const ParamSpec one{p.name, ParamType::Texture, Default::none(), "", p.range};
        validate(one, Node{&e, v.document});
      }
      break;
    case ParamType::Transforms:
      if (!j.is_array()) type_error("an array of transforms");
      for (const auto& e : j) parse_transform(Node{&e, v.document});
      break;
    case ParamType::ColorMap: validate_color_map(key, v); break;
  }
}

// Stops are [value, colour], values in [0, 1] and never decreasing (POV-Ray's color_map).
void Params::validate_color_map(const std::string& key, const Node& v) const {
  const Json& j = *v.json;
  if (!j.is_array() || j.empty())
    v.fail(key + " must be a non-empty array of [value, colour] stops, not " + describe_value(j));
  double previous = -kInfinity;
  for (const auto& e : j) {
    const Node stop{&e, v.document};
    const bool colour_ok = e.is_array() && e.size() == 2 &&
                           (is_number(e[1]) || e[1].is_object() ||
                            (e[1].is_array() && e[1].size() == 3 && std::all_of(e[1].begin(), e[1].end(), is_number)));
    if (!e.is_array() || e.size() != 2 || !is_number(e[0]))
      stop.fail(key + " stops are [value, colour], not " + describe_value(e));
    if (!colour_ok)
      stop.fail(key + " stop colours are a number, [r, g, b] or a texture object, not " + describe_value(e[1]));
    const Node value{&e[0], v.document};
    require_finite(value, key);
    const double x = number(value);
    if (x < 0 || x > 1) value.fail(key + " stop values must be in [0, 1], not " + format_number(x));
    if (x < previous)
      value.fail(key + " stops must be in increasing order of value: " + format_number(x) + " comes after " +
                 format_number(previous));
    previous = x;
    const Json& c = e[1];
    if (c.is_object()) continue;  // a texture, checked by its own schema when it is made
    for (const auto& channel : c.is_array() ? c : Json::array({c})) {
      const Node n{&channel, v.document};
      require_finite(n, key);
      if (number(n) < 0) n.fail(key + " colours must be >= 0, not " + format_number(number(n)));
    }
  }
}

const ParamSpec& Params::spec(std::string_view name) const {
  const ParamSpec* p = schema_.find(name);
  if (!p)
    throw std::logic_error("plugin \"" + schema_.name + "\" reads undeclared parameter \"" +
                           std::string(name) + "\"");
  return *p;
}

Node Params::value(std::string_view name) const {
  const ParamSpec& p = spec(name);
  const Node v = node_.member(p.name);
  if (!v.json->is_null()) return v;
  if (p.fallback.kind != Default::Kind::Value)
    throw std::logic_error("plugin \"" + schema_.name + "\" reads absent parameter \"" + p.name +
                           "\" without checking has()");
  return Node{&p.fallback.value, nullptr};
}

namespace {
Json matrix_json(const Transform& t) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) rows.push_back(t.matrix()[c][r]);
  return rows;
}
}  // namespace

Json Params::resolved(const std::function<Json(const ParamSpec&, const Node&)>& nested) const {
  Json out = Json::object();
  for (const ParamSpec& p : schema_.params) {
    if (!has(p.name) && p.fallback.kind != Default::Kind::Value) continue;
    const Node v = value(p.name);
    switch (p.type) {
      case ParamType::Texture:
      case ParamType::Material:
      case ParamType::Shape:
      case ParamType::Shapes: out[p.name] = nested(p, v); break;
      case ParamType::Textures: {
        const ParamSpec one{p.name, ParamType::Texture, Default::none(), ""};
        Json list = Json::array();
        for (const auto& e : *v.json) list.push_back(nested(one, Node{&e, v.document}));
        out[p.name] = list;
        break;
      }
      case ParamType::Transform: out[p.name] = matrix_json(parse_transform(v)); break;
      case ParamType::ColorMap: {  // a stop that is a texture resolves as a texture parameter does
        const ParamSpec stop{p.name, ParamType::Texture, Default::none(), ""};
        Json map = *v.json;
        for (size_t i = 0; i < map.size(); ++i)
          if (map[i][1].is_object()) map[i][1] = nested(stop, Node{&(*v.json)[i][1], v.document});
        out[p.name] = map;
        break;
      }
      case ParamType::Transforms: {
        Json list = Json::array();
        for (const Transform& t : get_transforms(p.name)) list.push_back(matrix_json(t));
        out[p.name] = list;
        break;
      }
      case ParamType::Path: {
        std::filesystem::path path = v.json->get<std::string>();
        if (path.is_relative() && v.document) path = v.document->base_dir() / path;
        out[p.name] = std::filesystem::absolute(path).lexically_normal().string();
        break;
      }
      default: out[p.name] = *v.json;
    }
  }
  return out;
}

bool Params::has(std::string_view name) const {
  spec(name);
  return !node_.member(std::string(name)).json->is_null();
}

SourceLocation Params::location(std::string_view name) const {
  const Node v = node_.member(std::string(name));
  return v.json->is_null() ? node_.location() : v.location();
}

SourceLocation Params::location(std::string_view name, size_t index) const {
  const Node v = node_.member(std::string(name));
  if (!v.json->is_array() || index >= v.json->size()) return location(name);
  return Node{&(*v.json)[index], v.document}.location();
}

void Params::fail(std::string_view name, const std::string& message) const {
  throw SceneError(location(name), "\"" + std::string(name) + "\": " + message);
}

double Params::get_float(std::string_view name) const { return value(name).json->get<double>(); }
int Params::get_int(std::string_view name) const {
  const auto v = value(name).json->get<int64_t>();
  if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min())
    fail(name, "integer out of range");
  return static_cast<int>(v);
}
bool Params::get_bool(std::string_view name) const { return value(name).json->get<bool>(); }
std::string Params::get_string(std::string_view name) const { return value(name).json->get<std::string>(); }

Vec3 Params::get_vec3(std::string_view name) const {
  const Json& j = *value(name).json;
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

Color Params::get_color(std::string_view name) const {
  const Json& j = *value(name).json;
  if (j.is_number()) return Color(j.get<double>());
  return Color(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

std::vector<double> Params::get_floats(std::string_view name) const {
  return value(name).json->get<std::vector<double>>();
}

std::vector<int64_t> Params::get_ints(std::string_view name) const {
  return value(name).json->get<std::vector<int64_t>>();
}

Transform Params::get_transform(std::string_view name) const { return parse_transform(value(name)); }

std::filesystem::path Params::get_path(std::string_view name) const {
  const Node v = value(name);
  std::filesystem::path p = v.json->get<std::string>();
  if (p.is_relative() && v.document) p = v.document->base_dir() / p;
  if (const std::string problem = read_scope_problem(p); !problem.empty())
    v.fail("\"" + std::string(name) + "\": " + problem);
  if (context_) context_->note_input(p);
  return p;
}

std::shared_ptr<const Texture> Params::get_texture(std::string_view name) const {
  return context_->texture(value(name));
}

std::shared_ptr<const Material> Params::get_material(std::string_view name) const {
  return context_->material(value(name));
}

std::shared_ptr<Shape> Params::get_shape(std::string_view name) const { return context_->shape(value(name)); }

std::vector<std::shared_ptr<Shape>> Params::get_shapes(std::string_view name) const {
  const Node list = value(name);
  std::vector<std::shared_ptr<Shape>> shapes;
  for (const auto& e : *list.json) shapes.push_back(context_->shape(Node{&e, list.document}));
  return shapes;
}

std::vector<std::shared_ptr<const Texture>> Params::get_textures(std::string_view name) const {
  const Node list = value(name);
  std::vector<std::shared_ptr<const Texture>> textures;
  for (const auto& e : *list.json) textures.push_back(context_->texture(Node{&e, list.document}));
  return textures;
}

std::vector<Transform> Params::get_transforms(std::string_view name) const {
  const Node list = value(name);
  std::vector<Transform> transforms;
  for (const auto& e : *list.json) transforms.push_back(parse_transform(Node{&e, list.document}));
  return transforms;
}

ColorMap Params::get_color_map(std::string_view name) const {
  std::vector<ColorStop> stops;
  for (const auto& e : *value(name).json) {
    const Json& c = e[1];
    stops.push_back({e[0].get<double>(), c.is_array()    ? Color(c[0].get<double>(), c[1].get<double>(), c[2].get<double>())
                                         : c.is_number() ? Color(c.get<double>())
                                                         : Color(0.0)});  // a texture: get_color_map_textures
  }
  return ColorMap(std::move(stops));
}

std::vector<std::shared_ptr<const Texture>> Params::get_color_map_textures(std::string_view name) const {
  const Node map = value(name);
  std::vector<std::shared_ptr<const Texture>> textures;
  bool any = false;
  for (const auto& e : *map.json) {
    const bool texture = e[1].is_object();
    textures.push_back(texture ? context_->texture(Node{&e[1], map.document}) : nullptr);
    any = any || texture;
  }
  if (!any) textures.clear();
  return textures;
}

Transform parse_transform(const Node& node) {
  const Json& j = *node.json;
  auto vec3 = [&](const Node& n, const std::string& what) {
    const Json& v = *n.json;
    if (v.is_number()) return Vec3(v.get<double>());
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      n.fail("\"" + what + "\" must be an array of 3 numbers");
    const Vec3 r(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    if (!is_finite(r)) n.fail("\"" + what + "\" must be finite");
    return r;
  };
  auto matrix = [&](const Node& n) {
    const Json& v = *n.json;
    if (!v.is_array() || v.size() != 16)
      n.fail("\"matrix\" must be 16 numbers, row by row (the last row 0 0 0 1)");
    Mat4 m(1.0);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        if (!v[r * 4 + c].is_number()) n.fail("\"matrix\" entries must be numbers");
        m[c][r] = v[r * 4 + c].get<double>();
      }
    if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
      n.fail("\"matrix\" must be affine: its last row must be 0 0 0 1");
    return m;
  };
  try {
    if (j.is_array() && j.size() == 16 && j[0].is_number()) return Transform(matrix(node));
    if (!j.is_array())
      node.fail("a transform is a list of steps such as [{\"scale\": 2}, {\"translate\": [0, 1, 0]}]");
    Transform t;
    for (const auto& step : j) {
      const Node s{&step, node.document};
      if (!step.is_object() || step.size() != 1)
        s.fail("each transform step is an object with one key: translate, scale, rotate or matrix");
      const auto first = step.begin();
      const std::string op = first.key();
      const Json& arg = first.value();
      const Node a{&arg, node.document};
      Transform m;
      if (op == "translate") m = Transform::translate(vec3(a, op));
      else if (op == "scale") m = Transform::scale(vec3(a, op));
      else if (op == "matrix") m = Transform(matrix(a));
      else if (op == "rotate") {
        if (!arg.is_object() || !arg.contains("axis") || !arg.contains("angle") || !arg["angle"].is_number())
          a.fail("\"rotate\" takes {\"axis\": [x, y, z], \"angle\": degrees}");
        m = Transform::rotate(vec3(a.member("axis"), "axis"), arg["angle"].get<double>());
      } else s.fail("unknown transform step \"" + op + "\" (translate, scale, rotate, matrix)");
      t = m * t;  // steps apply in the order written
    }
    return t;
  } catch (const std::invalid_argument& e) {
    node.fail(std::string("bad transform: ") + e.what());
  }
}

}  // namespace glint
