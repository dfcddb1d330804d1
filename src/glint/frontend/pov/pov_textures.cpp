// Textures: texture, pigment, finish, normal, interior and material blocks, and #default
// (docs/povray_import.md, "Textures").
#include "glint/frontend/pov/pov_parser.h"
#include "glint/contract/files.h"
#include "glint/render/image_library.h"

#include <set>

namespace glint::pov {

namespace {

bool is_color_start(const Token& t) {
  if (t.kind != TokenKind::Identifier) return t.is("<") || t.kind == TokenKind::Number;
  const std::string& w = t.text;
  return w == "color" || w == "colour" || w.rfind("rgb", 0) == 0 || w.rfind("srgb", 0) == 0 || w == "red" ||
         w == "green" || w == "blue" || w == "filter" || w == "transmit";
}

// The patterns glint takes with a colour map and the wave modifiers: gradient and the noise
// patterns (spotted is bozo under another name, in POV-Ray 3.7).
bool is_mapped_pattern(const std::string& w) {
  static const std::set<std::string> s = {"gradient", "wood",   "marble", "granite", "bozo",      "spotted",
                                          "onion",    "planar", "boxed",  "radial",  "spherical", "cylindrical",
                                          "wrinkles", "agate",  "cells",  "crackle", "leopard", "spiral1", "function",
                                          "mandel",   "julia",  "magnet", "ripples", "waves"};
  return s.count(w) > 0;
}
const char* const kMappedPatterns = "gradient, wood, marble, granite, bozo, onion, spherical, cylindrical, planar, "
                                    "boxed, radial, wrinkles, agate, cells, crackle, leopard, spiral1, function, "
                                    "mandel, julia, magnet, ripples, waves";

// Patterns POV-Ray has and glint does not translate yet.
const std::set<std::string>& later_patterns() {
  static const std::set<std::string> s = {
      "aoi", "bozo", "bumps", "density_file",
      "dents", "facets", "granite", "image_pattern",
      "marble", "object", "pavement", "quilted",
      "spiral2", "spotted", "square", "tiling", "triangular", "wood",
      "cubic", "slope", "pigment_pattern", "color_map", "colour_map", "pigment_map", "brick"};
  return s;
}

bool is_fractal(const std::string& w) { return w == "mandel" || w == "julia" || w == "magnet"; }

// Any pattern's name, translated or not.
bool is_pattern_word(const std::string& w) {
  return later_patterns().count(w) || is_mapped_pattern(w) || w == "average" || w == "hexagon";
}

}  // namespace

std::shared_ptr<const Texture> Parser::default_texture() const {
  static const auto fallback = std::make_shared<const Texture>();
  return default_texture_ ? default_texture_ : fallback;
}

// At '{' after `texture`.
std::shared_ptr<const Texture> Parser::texture_block() {
  expect("{");
  auto t = std::make_shared<Texture>(*default_texture());
  t->where = here();
  if (const auto v = base_value(Value::Type::Texture)) *t = *v->texture;
  const Token first = peek();
  if (first.is_word("checker")) {
    // A checker of two textures (docs/povray_import.md): the textures in its cells.
    next();
    auto pattern = std::make_shared<Texture>();
    pattern->where = here_of(first);
    pattern->pattern = "checker";
    for (int i = 0; i < 2; ++i) {
      if (i == 1) comma();
      if (!accept_word("texture")) fail("expected the checker's texture " + std::to_string(i + 1) + ", found " + peek().describe());
      pattern->entries.push_back(texture_block());
    }
    *t = *pattern;
  } else if (first.kind == TokenKind::Identifier &&
             is_pattern_word(first.text)) {
    unsupported("texture patterns (texture { " + first.text + " ... })");
  }
  const bool patterned = !t->pattern.empty();
  for (;;) {
    const Token k = peek();
    if (k.is("}")) break;
    Mat4 m(1.0);
    if (transform_modifier(m)) {
      t->transform = m * t->transform;
      continue;
    }
    next();
    const bool part = k.is_word("pigment") || k.is_word("finish") || k.is_word("normal");
    if (patterned && part) unsupported("changing a patterned texture's " + k.text);
    // A layered texture's pigment, finish or normal is its top layer's (measured on POV-Ray).
    Texture& target = part && !t->layers.empty() ? top_layer(*t) : *t;
    const Mat4 seen = &target == t.get() ? t->transform : t->transform * target.transform;
    if (k.is_word("pigment")) {
      target.pigment = changed_pigment(target.pigment.get(), seen);
    } else if (k.is_word("finish")) {
      expect("{");
      finish_block(target.finish);
    } else if (k.is_word("normal")) {
      if (auto n = normal_block()) {
        auto moved = std::make_shared<Normal>(*n);  // like the pigment: not moved by earlier transforms
        moved->pattern.transform = glm::inverse(seen) * moved->pattern.transform;
        target.normal = moved;
      }
    } else if (k.is_word("uv_mapping")) {
      unsupported("uv_mapping");
    } else if (k.is_word("checker") || k.is_word("tiles") || k.is_word("material_map") || k.is_word("texture_map") ||
               (k.kind == TokenKind::Identifier && is_pattern_word(k.text))) {
      unsupported("texture patterns (texture { " + k.text + " ... })");
    } else {
      fail_at(k, "expected pigment, finish, normal or a transformation in the texture, found " + k.describe());
    }
  }
  expect("}");
  return t;
}

// At `{` after `pigment`.
std::shared_ptr<const Pigment> Parser::pigment_block(const Pigment* base) {
  expect("{");
  auto p = base ? std::make_shared<Pigment>(*base) : std::make_shared<Pigment>();
  p->where = here();
  pigment_body(*p);
  expect("}");
  return p;
}

// A block pattern's colours or pigments (checker's two, hexagon's three), each optional from the
// first one left out, commas between them optional; what is left out keeps its default.
void Parser::block_entries(Pigment& p) {
  for (size_t i = 0; i < p.entries.size(); ++i) {
    if (i > 0 && !accept(",") && !is_block_entry(peek())) break;
    const Token& e = peek();
    if (e.is_word("pigment")) {
      next();
      p.entries[i] = pigment_block();
    } else if (is_block_entry(e)) {
      auto entry = std::make_shared<Pigment>();
      entry->color = color_expr();
      p.entries[i] = entry;
    } else if (i == 0) {
      break;
    } else {
      fail_at(e, "expected the " + p.pattern + "'s colour " + std::to_string(i + 1) + ", found " + e.describe());
    }
  }
}

// Whether a block pattern's next colour or pigment starts here.
bool Parser::is_block_entry(const Token& t) {
  return t.is_word("pigment") || is_color_start(t) ||
         (t.kind == TokenKind::Identifier && lookup(t.text) && lookup(t.text)->type == Value::Type::Color);
}

void Parser::pigment_body(Pigment& p) {
  if (peek().is_word("uv_mapping")) unsupported("uv_mapping");
  const Token first = peek();
  if (first.kind == TokenKind::Identifier && !is_color_start(first)) {
    const std::string& w = first.text;
    if (w == "checker" || w == "hexagon") {
      next();
      p.pattern = w;
      // POV-Ray's defaults: blue and green, and red for the hexagon's third.
      p.entries.clear();
      const Color5 defaults[3] = {{0, 0, 1, 0, 0}, {0, 1, 0, 0, 0}, {1, 0, 0, 0, 0}};
      for (size_t i = 0; i < (w == "checker" ? 2u : 3u); ++i) {
        auto entry = std::make_shared<Pigment>();
        entry->color = defaults[i];
        p.entries.push_back(entry);
      }
      block_entries(p);
    } else if (w == "function") {
      next();
      p.pattern = w;
      expect("{");
      p.function = function_body({"x", "y", "z"});
      expect("}");
    } else if (is_mapped_pattern(w)) {
      next();
      p.pattern = w;  // spotted is bozo's noise with the plain grey map (section 5)
      if (w == "gradient") {
        const Token at = peek();
        p.gradient = vector_expr();
        if (p.gradient == Vec3(0)) fail_at(at, "gradient needs a direction, not <0, 0, 0>");
      }
      if (w == "spiral1") p.arms = float_expr();
      if (is_fractal(w)) {
        fractal_header(p);
        if (accept(",")) float_expr();  // a normal's bump size, which a pigment ignores
      }
    } else if (w == "average") {
      next();
      p.pattern = w;
    } else if (w == "image_map") {
      next();
      p.pattern = w;
      image_map_block(p.image);
    } else if (later_patterns().count(w)) {
      unsupported("the pigment pattern " + w);
    } else if (const auto v = base_value(Value::Type::Pigment)) {
      p = *v->pigment;
    } else if (lookup(w)) {
      const Value& v = identifier_value(first);
      if (v.type == Value::Type::Color) {
        p.pattern.clear();  // a colour makes a pigment plain, whatever it was
        p.color = color_expr();
      } else {
        fail_at(first, "\"" + w + "\" is a " + type_name(v.type) + ", not a pigment or colour");
      }
    } else if (w != "quick_color" && w != "quick_colour" && w != "turbulence" && w != "translate" &&
               w != "rotate" && w != "scale" && w != "matrix" && w != "transform") {
      identifier_value(first);  // unknown identifier
    }
  } else if (is_color_start(first)) {
    p.pattern.clear();
    p.color = color_expr();
  }
  for (;;) {
    const Token k = peek();
    if (k.is("}") || k.is("]")) return;  // the end of a pigment block or of a pigment_map entry
    Mat4 m(1.0);
    if (transform_modifier(m)) {
      p.transform = m * p.transform;
      continue;
    }
    next();
    const bool noise = is_mapped_pattern(p.pattern);
    if (k.is_word("quick_color") || k.is_word("quick_colour")) {
      color_expr();
    } else if (noise && wave_modifier(p, k)) {
    } else if (noise && (k.is_word("color_map") || k.is_word("colour_map"))) {
      p.color_map = color_map_block();
      p.pigment_map.clear();
    } else if (noise && k.is_word("pigment_map")) {
      p.pigment_map = pigment_map_block();
      p.color_map = nullptr;
    } else if (p.pattern == "average" && k.is_word("pigment_map")) {
      p.pigment_map = pigment_map_block(true);
    } else if (k.is_word("turbulence") || k.is_word("warp") || k.is_word("octaves") || k.is_word("omega") ||
               k.is_word("lambda") || k.is_word("frequency") || k.is_word("phase") || k.is_word("noise_generator") ||
               k.is_word("poly_wave")) {
      unsupported(k.text + " in a pigment" + (noise ? "" : std::string(" other than ") + kMappedPatterns));
    } else if (k.is_word("color_map") || k.is_word("colour_map") || k.is_word("pigment_map")) {
      unsupported(k.text + (noise ? "" : std::string(" outside ") + kMappedPatterns));
    } else {
      fail_at(k, "expected a pigment modifier or '}', found " + k.describe());
    }
  }
}

// At `{` after `pigment_map`: `[value pigment]` entries, the pigment as inside `pigment { }`,
// the comma after the value optional. For average the values are weights, each 1 if left out.
std::vector<std::pair<double, std::shared_ptr<const Pigment>>> Parser::pigment_map_block(bool weights) {
  expect("{");
  if (peek().kind == TokenKind::Identifier) unsupported("a declared pigment_map");
  std::vector<std::pair<double, std::shared_ptr<const Pigment>>> map;
  while (!accept("}")) {
    expect("[");
    const Token value = peek();
    const double at = !weights || starts_float(value) ? float_expr() : 1.0;
    if (weights && !(at >= 0)) fail_at(value, "an average's weights must not be negative");
    accept(",");
    auto entry = std::make_shared<Pigment>();
    entry->where = here();
    pigment_body(*entry);
    expect("]");
    if (weights) {
      map.emplace_back(at, entry);
      continue;
    }
    // A value below the one before it makes a sharp step there, as in a color_map.
    map.emplace_back(map.empty() ? at : std::max(at, map.back().first), entry);
  }
  if (map.empty()) fail_at(peek(), "a pigment_map needs at least one entry");
  return map;
}

// At `{` after `color_map`: `[value colour]` entries, the older `[a, b colour1 colour2]` (a blend
// from a to b: two entries), or a declared color_map.
std::shared_ptr<const ColorMap> Parser::color_map_block() {
  expect("{");
  if (const auto v = base_value(Value::Type::ColorMap)) {
    expect("}");
    return v->color_map;
  }
  auto m = std::make_shared<ColorMap>();
  auto colour = [&] {
    const Token c = peek();
    const bool declared = c.kind == TokenKind::Identifier && lookup(c.text) && lookup(c.text)->type == Value::Type::Color;
    if (!is_color_start(c) && !declared) fail_at(c, "expected a colour in the color_map entry, found " + c.describe());
    return color_expr();
  };
  while (!accept("}")) {
    expect("[");
    std::vector<double> at = {float_expr()};
    const bool comma = accept(",");
    if (peek().kind == TokenKind::Number || (comma && !is_color_start(peek()) && !peek().is_word("color")))
      at.push_back(float_expr());
    // A value below the one before it (POV-Ray's own woods.inc has one) makes a sharp step there.
    for (const double a : at) m->push_back({m->empty() ? a : std::max(a, m->back().first), colour()});
    expect("]");
  }
  if (m->empty()) fail_at(peek(), "a color_map needs at least one entry");
  return m;
}

// At the token after `finish {`; ends after '}'.
void Parser::finish_block(Finish& f) {
  f.where = here();
  if (const auto v = base_value(Value::Type::Finish)) f = *v->finish;
  auto color3 = [&]() {
    const Color5 c = color_expr();
    return Vec3(c[0], c[1], c[2]);
  };
  auto flag = [&]() { return starts_float(peek()) ? float_expr() != 0 : true; };
  for (;;) {
    const Token k = next();
    if (k.is("}")) return;
    const std::string& w = k.text;
    if (k.kind != TokenKind::Identifier) fail_at(k, "expected a finish item or '}', found " + k.describe());
    if (w == "ambient") {
      f.ambient = color3();
    } else if (w == "emission") {
      f.emission = color3();
    } else if (w == "diffuse") {
      if (accept_word("albedo")) unsupported("diffuse albedo");
      f.diffuse = float_expr();
      if (accept(",")) unsupported("a second diffuse value (back-lit diffuse)");
    } else if (w == "brilliance") {
      f.brilliance = float_expr();
    } else if (w == "phong") {
      if (accept_word("albedo")) unsupported("phong albedo");
      f.phong = float_expr();
    } else if (w == "phong_size") {
      f.phong_size = float_expr();
    } else if (w == "specular") {
      if (accept_word("albedo")) unsupported("specular albedo");
      f.specular = float_expr();
    } else if (w == "roughness") {
      f.roughness = float_expr();
    } else if (w == "metallic") {
      f.metallic = starts_float(peek()) ? float_expr() : 1.0;
    } else if (w == "reflection") {
      if (accept("{")) {
        const Vec3 a = color3();
        if (accept(",") || is_color_start(peek())) {  // the comma may be left out
          f.reflection_min = a;
          f.reflection_max = color3();
        } else {
          f.reflection_min = f.reflection_max = a;
        }
        for (;;) {
          const Token r = next();
          if (r.is("}")) break;
          if (r.is_word("fresnel")) {
            f.fresnel = flag();
          } else if (r.is_word("falloff")) {
            f.reflection_falloff = float_expr();
          } else if (r.is_word("exponent")) {
            f.reflection_exponent = float_expr();
          } else if (r.is_word("metallic")) {
            f.reflection_metallic = starts_float(peek()) ? float_expr() : 1.0;
          } else {
            fail_at(r, "expected fresnel, falloff, exponent, metallic or '}' in reflection, found " + r.describe());
          }
        }
        // `{ A fresnel }` alone means from 0 to A.
        if (f.fresnel && f.reflection_min == f.reflection_max) f.reflection_min = Vec3(0);
      } else {
        f.reflection_min = f.reflection_max = color3();
      }
    } else if (w == "reflection_exponent") {
      f.reflection_exponent = float_expr();
    } else if (w == "conserve_energy") {
      f.conserve_energy = flag();
    } else if (w == "refraction") {
      f.refraction = float_expr();
    } else if (w == "ior") {
      f.ior = float_expr();
    } else if (w == "crand") {
      f.crand = float_expr();
      if (!(f.crand >= 0)) fail_at(k, "crand must not be negative");
    } else if (w == "irid" || w == "subsurface" || w == "caustics" || w == "fade_distance" ||
               w == "fade_power") {
      unsupported("finish " + w);
    } else {
      fail_at(k, "expected a finish item or '}', found " + k.describe());
    }
  }
}

// After a mapped pattern's modifier word k: turbulence, octaves, omega, lambda, frequency, phase,
// the wave shapes, and the pattern's own (crackle's form, metric, offset and solid, agate's
// agate_turb). False (nothing read) for any other word.
bool Parser::wave_modifier(Pigment& p, const Token& k) {
  if (is_fractal(p.pattern) && (k.is_word("exponent") || k.is_word("interior") || k.is_word("exterior"))) {
    fractal_modifier(p, k);
  } else if (p.pattern == "crackle" && k.is_word("form")) {
    p.form = vector_expr();
  } else if (p.pattern == "crackle" && k.is_word("metric")) {
    p.metric = float_expr();
    if (!(p.metric > 0)) fail_at(k, "crackle's metric must be above 0");
  } else if (p.pattern == "crackle" && k.is_word("offset")) {
    p.offset = float_expr();
  } else if (p.pattern == "crackle" && k.is_word("solid")) {
    p.solid = true;
  } else if (p.pattern == "agate" && k.is_word("agate_turb")) {
    p.agate_turb = float_expr();
  } else if (k.is_word("turbulence")) {
    p.wave.turbulence = vector_expr();
  } else if (k.is_word("octaves")) {
    const double n = float_expr();
    if (!(n >= 1 && n <= 10)) fail_at(k, "octaves must be 1 to 10");
    p.wave.octaves = int(n);
  } else if (k.is_word("omega") || k.is_word("lambda") || k.is_word("frequency") || k.is_word("phase")) {
    const double x = float_expr();
    (k.is_word("omega") ? p.wave.omega : k.is_word("lambda") ? p.wave.lambda
                                        : k.is_word("frequency") ? p.wave.frequency : p.wave.phase) = x;
  } else if (k.is_word("ramp_wave") || k.is_word("triangle_wave") || k.is_word("sine_wave") ||
             k.is_word("scallop_wave") || k.is_word("cubic_wave")) {
    p.wave.wave = k.text.substr(0, k.text.size() - 5);
  } else {
    return false;
  }
  return true;
}

// At '{' after image_map: `[type] "file" [gamma G | srgb] [premultiplied B]` and the bitmap
// modifiers (docs/povray_model.md section 5, "image_map").
void Parser::image_map_block(Pigment::ImageMap& m) {
  expect("{");
  static const std::set<std::string> kTypes = {"exr", "gif", "hdr", "iff", "jpeg", "pgm", "png",
                                               "pot", "ppm", "sys", "tga", "tiff", "bmp"};
  std::string type;
  if (peek().kind == TokenKind::Identifier && kTypes.count(peek().text)) type = next().text;
  const Token at = peek();
  const std::string name = string_expr();
  std::filesystem::path found = find_file(name);
  // A name without its extension is found with the type's, as POV-Ray finds it.
  if (found.empty() && !type.empty() && std::filesystem::path(name).extension().empty())
    for (const std::string& ext : type == "jpeg" ? std::vector<std::string>{".jpg", ".jpeg"}
                                  : type == "tiff" ? std::vector<std::string>{".tif", ".tiff"}
                                                   : std::vector<std::string>{"." + type})
      if (found.empty()) found = find_file(name + ext);
  if (found.empty()) fail_at(at, "cannot find the image \"" + name + "\" beside the scene or in the include folders");
  if (const std::string problem = read_scope_problem(found); !problem.empty())
    fail_at(at, "cannot read the image \"" + name + "\": " + problem);
  scene_.inputs.push_back(found);
  m.file = std::filesystem::absolute(found).string();
  try {
    const ImageInfo info = image_library().info(found);
    m.alpha = info.channels == 2 || info.channels >= 4;
  } catch (const std::exception& e) {
    fail_at(at, e.what());
  }
  for (;;) {
    const Token k = next();
    if (k.is("}")) return;
    if (k.is_word("gamma")) {
      if (accept_word("srgb")) {
        m.gamma = 0;
        m.srgb = true;
      } else {
        const Token g = peek();
        m.gamma = float_expr();
        m.srgb = false;
        if (!(m.gamma > 0)) fail_at(g, "an image's gamma must be above 0");
      }
    } else if (k.is_word("premultiplied")) {
      float_expr();  // alpha is read straight, as POV-Ray reads PNG
    } else if (k.is_word("map_type")) {
      const Token t = peek();
      const double type = float_expr();
      if (type == 5) unsupported("image_map map_type 5 (torus)");
      if (type != 0 && type != 1 && type != 2) fail_at(t, "image_map's map_type must be 0, 1, 2 or 5");
      m.map_type = int(type);
    } else if (k.is_word("once")) {
      m.once = true;
    } else if (k.is_word("interpolate")) {
      const Token t = peek();
      const double type = float_expr();
      if (type == 3) unsupported("image_map interpolate 3 (bicubic)");
      if (type != 0 && type != 2 && type != 4) fail_at(t, "image_map's interpolate must be 0, 2, 3 or 4");
      m.interpolate = int(type);
    } else if (k.is_word("filter") || k.is_word("transmit")) {
      if (!accept_word("all")) unsupported("image_map " + k.text + " of one palette entry");
      (k.is_word("filter") ? m.filter_all : m.transmit_all) = float_expr();
    } else if (k.is_word("use_alpha")) {
    } else {
      fail_at(k, "expected an image_map modifier or '}', found " + k.describe());
    }
  }
}

// After mandel, julia or magnet: `mandel N`, `julia <re, im>, N`, `magnet 1|2 mandel N` or
// `magnet 1|2 julia <re, im>, N`.
void Parser::fractal_header(Pigment& p) {
  Pigment::Fractal& f = p.fractal;
  std::string set = p.pattern;
  if (set == "magnet") {
    const Token at = peek();
    const double type = float_expr();
    if (type != 1 && type != 2) fail_at(at, "the magnet type must be 1 or 2");
    f.formula = int(type);
    const Token word = next();
    if (!word.is_word("mandel") && !word.is_word("julia"))
      fail_at(word, "expected mandel or julia after the magnet type, found " + word.describe());
    set = word.text;
  }
  f.julia = set == "julia";
  if (f.julia) {
    const Vec3 c = vector_expr();
    f.c_re = c.x;
    f.c_im = c.y;
    accept(",");
  }
  const Token at = peek();
  const double n = float_expr();
  if (!(n >= 1 && n <= double(1 << 20)))
    fail_at(at, "a fractal's iterations must be 1 to " + std::to_string(1 << 20));
  f.iterations = int(n);
}

// exponent E, interior T, F and exterior T, F of a fractal pattern.
void Parser::fractal_modifier(Pigment& p, const Token& k) {
  Pigment::Fractal& f = p.fractal;
  const Token at = peek();
  const double v = float_expr();
  if (k.is_word("exponent")) {
    if (!(v >= 2 && v <= 33) || v != std::floor(v)) fail_at(at, "a fractal's exponent must be a whole number 2 to 33");
    if (f.formula != 0 && v != 2) fail_at(at, "the magnet patterns take no exponent");
    f.exponent = int(v);
    return;
  }
  const bool inside = k.is_word("interior");
  if (!(v >= 0 && v <= (inside ? 6 : 8)) || v != std::floor(v))
    fail_at(at, std::string("a fractal's ") + (inside ? "interior type must be 0 to 6" : "exterior type must be 0 to 8"));
  expect(",");
  const Token factor_at = peek();
  const double factor = float_expr();
  if (!inside && v >= 7 && !(factor > 0)) fail_at(factor_at, "exterior types 7 and 8 need a factor above 0");
  (inside ? f.interior : f.exterior) = int(v);
  (inside ? f.interior_factor : f.exterior_factor) = factor;
}

// At '{' after `normal`: `normal { [Id] [PATTERN [amount]] [modifiers] }`, starting from the
// identifier's normal or else the default texture's (docs/povray_model.md section 6). The
// patterns are the value patterns glint has (their slope perturbs the normal) and bumps (a noise
// height). Null for a block that leaves the surface's own normal.
std::shared_ptr<const Normal> Parser::normal_block() {
  expect("{");
  auto n = std::make_shared<Normal>();
  n->where = here();
  bool given = false;
  if (const auto v = base_value(Value::Type::Normal)) {
    *n = *v->normal;
    given = true;
  } else if (const auto& d = default_texture()->normal) {
    *n = *d;
    given = true;
  }
  const Token first = peek();
  const std::string& w = first.text;
  if (first.kind == TokenKind::Identifier &&
      (is_mapped_pattern(w) || w == "checker" || w == "hexagon" || w == "bumps")) {
    next();
    n->pattern = Pigment{};
    n->pattern.pattern = w == "spotted" ? "bozo" : w;
    n->pattern.where = here_of(first);
    n->where = here_of(first);
    if (w == "gradient") {
      const Token at = peek();
      n->pattern.gradient = vector_expr();
      if (n->pattern.gradient == Vec3(0)) fail_at(at, "gradient needs a direction, not <0, 0, 0>");
      accept(",");
    }
    if (w == "spiral1") {
      n->pattern.arms = float_expr();
      accept(",");
    }
    if (is_fractal(w)) {
      fractal_header(n->pattern);
      accept(",");
    }
    if (w == "function") {
      expect("{");
      n->pattern.function = function_body({"x", "y", "z"});
      expect("}");
    }
    if ((w == "checker" || w == "hexagon") && peek().is_word("normal"))
      unsupported("a " + w + " of normals (normal { " + w + " normal {...} })");
    n->amount = starts_float(peek()) ? float_expr() : 0.5;
    given = true;
  } else if (first.kind == TokenKind::Identifier && (later_patterns().count(w) || w == "bump_map" || w == "dents" || w == "wrinkles" || w == "facets" ||
                                                     w == "average")) {
    unsupported("the normal pattern " + w);
  }
  for (;;) {
    const Token k = peek();
    if (k.is("}")) break;
    Mat4 m(1.0);
    if (transform_modifier(m)) {
      n->pattern.transform = m * n->pattern.transform;
      continue;
    }
    next();
    const bool waves = is_mapped_pattern(n->pattern.pattern);
    if (k.is_word("bump_size")) {
      n->amount = float_expr();
    } else if (k.is_word("accuracy")) {
      n->accuracy = float_expr();
      if (!(n->accuracy > 0)) fail_at(k, "accuracy must be above 0");
    } else if (k.is_word("no_bump_scale")) {
      if (starts_float(peek()) ? float_expr() != 0 : true) unsupported("no_bump_scale");
    } else if (waves && wave_modifier(n->pattern, k)) {
    } else if (n->pattern.pattern == "bumps" && (k.is_word("ramp_wave") || k.is_word("triangle_wave") ||
                                                 k.is_word("sine_wave") || k.is_word("scallop_wave") ||
                                                 k.is_word("cubic_wave"))) {
      // bumps perturbs the normal with its own function, which takes no wave shape (POV-Ray
      // ignores one).
    } else if (k.is_word("slope_map") || k.is_word("normal_map") || k.is_word("warp") || k.is_word("turbulence") ||
               k.is_word("noise_generator") || k.is_word("octaves") || k.is_word("omega") || k.is_word("lambda") ||
               k.is_word("frequency") || k.is_word("phase") || k.is_word("poly_wave")) {
      unsupported(k.text + " in a normal" + (n->pattern.pattern.empty() ? "" : " " + n->pattern.pattern));
    } else {
      fail_at(k, "expected a normal pattern or modifier or '}', found " + k.describe());
    }
  }
  expect("}");
  if (!given) return nullptr;
  return n;
}

Interior Parser::interior_block() {
  expect("{");
  Interior in;
  in.where = here();
  if (const auto v = base_value(Value::Type::Interior)) in = *v->interior;
  for (;;) {
    const Token k = next();
    if (k.is("}")) return in;
    const std::string& w = k.text;
    if (w == "ior") {
      in.ior = float_expr();
    } else if (w == "fade_distance") {
      in.fade_distance = float_expr();
    } else if (w == "fade_power") {
      in.fade_power = float_expr();
    } else if (w == "fade_color" || w == "fade_colour") {
      const Color5 c = color_expr();
      in.fade_color = Vec3(c[0], c[1], c[2]);
    } else if (w == "caustics" || w == "dispersion" || w == "dispersion_samples" || w == "media") {
      unsupported("interior " + w);
    } else {
      fail_at(k, "expected ior, fade_distance, fade_power, fade_color or '}' in interior, found " + k.describe());
    }
  }
}

void Parser::material_block(Object& o) {
  expect("{");
  if (const auto v = base_value(Value::Type::Material)) {
    if (v->material->texture) attach_texture(o, v->material->texture);
    if (v->material->interior) o.interior = v->material->interior;
  }
  for (;;) {
    const Token k = peek();
    if (k.is("}")) break;
    Mat4 m(1.0);
    if (transform_modifier(m)) {
      // A material's transforms move its texture, not the object.
      if (o.texture) {
        auto t = std::make_shared<Texture>(*o.texture);
        t->transform = m * t->transform;
        o.texture = t;
      }
      continue;
    }
    next();
    if (k.is_word("texture")) {
      attach_texture(o, texture_block());
    } else if (k.is_word("interior")) {
      o.interior = interior_block();
    } else {
      fail_at(k, "expected texture, interior or a transformation in material, found " + k.describe());
    }
  }
  expect("}");
}

// At `{` after a pigment that changes a texture's: POV-Ray starts from the pigment there (its
// pattern, map and transforms stay unless given again, as its renders show) and applies the new
// transforms after everything before them; a pigment where there was none is not moved by the
// texture's transforms given before it. `seen`: the texture's transforms over the pigment's.
std::shared_ptr<const Pigment> Parser::changed_pigment(const Pigment* base, const Mat4& seen) {
  auto p = std::make_shared<Pigment>(*pigment_block(base));
  if (!base) {
    p->transform = glm::inverse(seen) * p->transform;
  } else {
    const Mat4 added = p->transform * glm::inverse(base->transform);
    p->transform = glm::inverse(seen) * added * seen * base->transform;
  }
  return p;
}

Texture& Parser::top_layer(Texture& layered) {
  auto top = std::make_shared<Texture>(*layered.layers.back());
  Texture& result = *top;
  layered.layers.back() = std::move(top);
  return result;
}

void Parser::add_layer(Texture& layered, std::shared_ptr<const Texture> t) {
  if (t->layers.empty()) {
    layered.layers.push_back(std::move(t));
    return;
  }
  for (const auto& layer : t->layers) {
    auto moved = std::make_shared<Texture>(*layer);
    moved->transform = t->transform * moved->transform;
    layered.layers.push_back(moved);
  }
}

void Parser::attach_texture(Object& o, std::shared_ptr<const Texture> t) {
  o.texture = std::move(t);
  o.texture_to_object = glm::inverse(o.transform);
}

}  // namespace glint::pov
