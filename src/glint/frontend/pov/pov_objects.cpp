// Objects: the finite and infinite solids, polygons and meshes, CSG, and the object modifiers
// (docs/povray_import.md, "Objects").
#include "glint/frontend/pov/pov_parser.h"
#include "glint/frontend/pov/pov_transforms.h"
#include "glint/contract/files.h"

#include <cmath>
#include <set>

namespace glint::pov {

namespace {

Json json_vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

const std::set<std::string>& translated_shapes() {
  static const std::set<std::string> s = {"sphere", "box", "cylinder", "cone", "plane", "torus", "disc", "polygon",
                                          "triangle", "smooth_triangle", "mesh", "mesh2", "quadric", "quartic",
                                          "cubic", "poly", "polynomial", "text", "prism", "isosurface", "superellipsoid", "blob", "lathe",
                                          "bicubic_patch", "union", "merge", "intersection", "difference", "object"};
  return s;
}

const std::set<std::string>& later_shapes() {
  static const std::set<std::string> s = {"height_field", "julia_fractal", "lemon",
                                          "ovus", "parametric", "sor", "sphere_sweep", "light_group"};
  return s;
}

}  // namespace

bool Parser::is_object_keyword(const std::string& word) const {
  return translated_shapes().count(word) || later_shapes().count(word);
}

std::shared_ptr<const Object> Parser::object_item() {
  const Token k = next();
  if (later_shapes().count(k.text)) throw Unsupported(here_of(k), k.text + " is not supported yet");
  if (k.text == "union" || k.text == "merge" || k.text == "intersection" || k.text == "difference")
    return csg(k.text);
  if (k.text == "object") {
    expect("{");
    std::shared_ptr<Object> o;
    const Token t = peek();
    if (t.kind == TokenKind::Identifier && is_object_keyword(t.text)) {
      o = std::make_shared<Object>(*object_item());
    } else if (const auto v = base_value(Value::Type::Object)) {
      o = std::make_shared<Object>(*v->object);
    } else if (const auto l = base_value(Value::Type::Light)) {
      // A light source used as an object: moved by the object's transformations.
      o = std::make_shared<Object>();
      o->type = "union";
      o->where = here_of(t);
      o->lights.push_back(l->light);
    } else if (t.kind == TokenKind::Identifier) {
      const Value& v = identifier_value(t);
      fail_at(t, "\"" + t.text + "\" is a " + type_name(v.type) + ", not an object");
    } else {
      fail_at(t, "object { } needs an object identifier or an object, found " + t.describe());
    }
    object_modifiers(*o);
    return o;
  }
  auto o = shape(k.text);
  o->where = here_of(k);
  return o;
}

SourceLocation Parser::here_of(const Token& t) const { return {frames_.back().file->file, t.line}; }

std::shared_ptr<Object> Parser::shape(const std::string& k) {
  auto o = std::make_shared<Object>();
  expect("{");
  Json& p = o->params;
  if (k == "sphere") {
    o->type = "sphere";
    p["center"] = json_vec(vector_expr());
    comma();
    p["radius"] = float_expr();
  } else if (k == "box") {
    o->type = "box";  // POV-Ray takes the two corners in either order
    const Vec3 a = vector_expr();
    comma();
    const Vec3 b = vector_expr();
    p["min"] = json_vec(glm::min(a, b));
    p["max"] = json_vec(glm::max(a, b));
  } else if (k == "cylinder") {
    o->type = "cylinder";
    p["base"] = json_vec(vector_expr());
    comma();
    p["cap"] = json_vec(vector_expr());
    comma();
    p["radius"] = float_expr();
  } else if (k == "cone") {
    o->type = "cone";
    p["base"] = json_vec(vector_expr());
    comma();
    p["base_radius"] = float_expr();
    comma();
    p["cap"] = json_vec(vector_expr());
    comma();
    p["cap_radius"] = float_expr();
  } else if (k == "plane") {
    o->type = "plane";
    p["normal"] = json_vec(vector_expr());
    comma();
    p["offset"] = float_expr();
  } else if (k == "torus") {
    o->type = "torus";
    p["major_radius"] = float_expr();
    comma();
    p["minor_radius"] = float_expr();
  } else if (k == "disc") {
    o->type = "disc";
    p["center"] = json_vec(vector_expr());
    comma();
    p["normal"] = json_vec(vector_expr());
    comma();
    p["radius"] = float_expr();
    if (accept(",")) p["inner_radius"] = float_expr();
  } else if (k == "polygon") {
    polygon_points(*o);
  } else if (k == "triangle" || k == "smooth_triangle") {
    o->type = "mesh";
    mesh_normals_.clear();
    triangles(*o, k == "smooth_triangle");
    set_mesh_normals(*o, k == "smooth_triangle");
  } else if (k == "mesh") {
    o->type = "mesh";
    mesh_body(*o);
  } else if (k == "mesh2") {
    o->type = "mesh";
    mesh2_body(*o);
  } else if (k == "quadric") {
    o->type = "quadric";
    Json c = Json::array();
    for (int i = 0; i < 3; ++i) {
      for (double v : vector_n(3)) c.push_back(v);
      comma();
    }
    c.push_back(float_expr());
    p["coefficients"] = c;
  } else if (k == "bicubic_patch") {
    bicubic_patch_body(*o);
  } else if (k == "quartic" || k == "cubic" || k == "poly" || k == "polynomial") {
    polynomial_body(*o, k);
  } else if (k == "text") {
    text_body(*o);
  } else if (k == "prism") {
    prism_body(*o);
  } else if (k == "isosurface") {
    isosurface_body(*o);
  } else if (k == "superellipsoid") {
    superellipsoid_body(*o);
  } else if (k == "blob") {
    blob_body(*o);
  } else if (k == "lathe") {
    lathe_body(*o);
  } else {
    fail("\"" + k + "\" is not an object");
  }
  object_modifiers(*o);
  return o;
}

void Parser::polygon_points(Object& o) {
  o.type = "polygon";
  const double n = float_expr();
  if (n < 3 || n > 1e6 || n != std::floor(n)) fail("a polygon needs a whole number of points, at least 3");
  std::vector<Vec3> pts;
  for (int i = 0; i < int(n); ++i) {
    comma();
    const auto v = vector_n(3);
    pts.emplace_back(v[0], v[1], v[2]);
  }
  // POV-Ray closes each loop by repeating its first point; the first loop is the outline, any
  // others are holes in it.
  std::vector<std::vector<Vec3>> loops;
  std::vector<Vec3> cur;
  for (const Vec3& q : pts) {
    if (!cur.empty() && cur.size() >= 3 && q == cur.front()) {
      loops.push_back(cur);
      cur.clear();
      continue;
    }
    cur.push_back(q);
  }
  if (!cur.empty()) loops.push_back(cur);  // a last loop left open: POV-Ray closes it
  auto flat = [](const std::vector<Vec3>& loop, Json& out) {
    for (const Vec3& q : loop) out.push_back(q.x), out.push_back(q.y), out.push_back(q.z);
  };
  Json outline = Json::array(), holes = Json::array(), sizes = Json::array();
  flat(loops[0], outline);
  for (size_t i = 1; i < loops.size(); ++i) {
    flat(loops[i], holes);
    sizes.push_back(loops[i].size());
  }
  o.params["points"] = outline;
  if (!sizes.empty()) {
    o.params["holes"] = holes;
    o.params["hole_sizes"] = sizes;
  }
}

// triangle { a, b, c } or smooth_triangle { a, na, b, nb, c, nc }, appended to a mesh's arrays.
void Parser::triangles(Object& o, bool smooth) {
  Json& p = o.params;
  if (!p.contains("positions")) {
    p["positions"] = Json::array();
    p["indices"] = Json::array();
  }
  const size_t base = p["positions"].size() / 3;
  Vec3 v[3], n[3];
  for (int i = 0; i < 3; ++i) {
    if (i > 0) comma();
    v[i] = vector_expr();
    if (smooth) {
      comma();
      n[i] = vector_expr();
    }
  }
  if (!smooth) {
    const Vec3 f = glm::cross(v[1] - v[0], v[2] - v[0]);
    for (auto& x : n) x = glm::length(f) > 0 ? glm::normalize(f) : Vec3(0);
  }
  for (int i = 0; i < 3; ++i) {
    for (int c = 0; c < 3; ++c) p["positions"].push_back(v[i][c]);
    p["indices"].push_back(base + size_t(i));
    mesh_normals_.push_back(n[i]);
  }
}

// Smooth meshes get a normal per corner (flat triangles among them their face normal).
void Parser::set_mesh_normals(Object& o, bool smooth) {
  if (smooth) {
    Json normals = Json::array();
    for (const Vec3& n : mesh_normals_) normals.push_back(n.x), normals.push_back(n.y), normals.push_back(n.z);
    o.params["normals"] = normals;
    o.params["smooth"] = true;
  }
  mesh_normals_.clear();
}

void Parser::mesh_body(Object& o) {
  mesh_normals_.clear();
  bool smooth = false;
  while (peek().is_word("triangle") || peek().is_word("smooth_triangle")) {
    const bool s = next().text == "smooth_triangle";
    smooth |= s;
    expect("{");
    triangles(o, s);
    if (peek().is_word("texture")) unsupported("a texture on one triangle of a mesh");
    expect("}");
  }
  if (!o.params.contains("positions")) fail("a mesh needs at least one triangle");
  set_mesh_normals(o, smooth);
}

void Parser::mesh2_body(Object& o) {
  auto vector_list = [&](size_t dims) {
    expect("{");
    const double n = float_expr();
    if (n < 0 || n > 5e7) fail("a list size must be 0 to 50000000");
    std::vector<std::vector<double>> out;
    for (int i = 0; i < int(n); ++i) {
      comma();
      out.push_back(vector_n(dims));
    }
    accept(",");
    expect("}");
    return out;
  };
  std::vector<std::vector<double>> vertices, normals, faces, normal_faces;
  for (;;) {
    const Token& t = peek();
    if (t.is_word("vertex_vectors")) {
      next();
      vertices = vector_list(3);
    } else if (t.is_word("normal_vectors")) {
      next();
      normals = vector_list(3);
    } else if (t.is_word("uv_vectors")) {
      next();
      vector_list(2);  // only image maps and uv patterns use them, and neither is translated yet
    } else if (t.is_word("texture_list")) {
      unsupported("mesh2 texture_list (a texture per triangle)");
    } else if (t.is_word("face_indices")) {
      next();
      expect("{");
      const double n = float_expr();
      if (n < 0 || n > 5e7) fail("a list size must be 0 to 50000000");
      for (int i = 0; i < int(n); ++i) {
        comma();
        faces.push_back(vector_n(3));
        if (peek().is(",") && !peek_after_comma_is_vector()) unsupported("mesh2 texture indices in face_indices");
      }
      accept(",");
      expect("}");
    } else if (t.is_word("normal_indices")) {
      next();
      normal_faces = vector_list(3);
    } else if (t.is_word("uv_indices")) {
      next();
      vector_list(3);
    } else {
      break;
    }
  }
  if (vertices.empty() || faces.empty()) fail("a mesh2 needs vertex_vectors and face_indices");
  auto check = [&](double i, size_t n, const char* what) {
    if (i < 0 || i >= double(n) || i != std::floor(i))
      fail(std::string(what) + " index " + std::to_string(i) + " is not one of the " + std::to_string(n) + " listed");
    return size_t(i);
  };
  Json pos = Json::array(), idx = Json::array(), nrm = Json::array();
  const bool smooth = !normals.empty();
  if (smooth && !normal_faces.empty() && normal_faces.size() != faces.size())
    fail("mesh2 normal_indices must list as many triangles as face_indices");
  // One vertex per triangle corner: positions and normals may be indexed separately.
  for (size_t f = 0; f < faces.size(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const size_t vi = check(faces[f][size_t(c)], vertices.size(), "face");
      for (int k = 0; k < 3; ++k) pos.push_back(vertices[vi][size_t(k)]);
      idx.push_back(f * 3 + size_t(c));
      if (smooth) {
        const size_t ni = normal_faces.empty() ? check(faces[f][size_t(c)], normals.size(), "normal")
                                               : check(normal_faces[f][size_t(c)], normals.size(), "normal");
        for (int k = 0; k < 3; ++k) nrm.push_back(normals[ni][size_t(k)]);
      }
    }
  }
  o.params["positions"] = pos;
  o.params["indices"] = idx;
  if (smooth) {
    o.params["normals"] = nrm;
    o.params["smooth"] = true;
  }
}

// After a face's <a, b, c>: whether the ',' that follows leads to the next face (a vector) rather
// than to a texture index.
bool Parser::peek_after_comma_is_vector() {
  const Frame& f = frames_.back();
  const auto& toks = f.file->tokens;
  return f.pos + 1 < toks.size() && (toks[f.pos + 1].is("<") || toks[f.pos + 1].is("}"));
}

void Parser::bicubic_patch_body(Object& o) {
  o.type = "bezier_patch";
  int steps = 3;
  for (;;) {
    const Token& t = peek();
    if (t.is_word("type")) {
      next();
      float_expr();
    } else if (t.is_word("flatness")) {
      next();
      float_expr();
    } else if (t.is_word("u_steps") || t.is_word("v_steps")) {
      next();
      steps = std::max(steps, int(float_expr()));
    } else if (t.is_word("accuracy")) {
      next();
      float_expr();
    } else {
      break;
    }
  }
  Json pts = Json::array();
  comma();  // some scenes put one after the last setting
  for (int i = 0; i < 16; ++i) {
    if (i > 0) comma();
    for (double v : vector_n(3)) pts.push_back(v);
  }
  o.params["points"] = pts;
  o.params["subdivisions"] = 1 << std::clamp(steps, 0, 8);
}

std::shared_ptr<Object> Parser::csg(const std::string& op) {
  auto o = std::make_shared<Object>();
  o->type = op;
  o->where = here();
  expect("{");
  for (;;) {
    const Token& t = peek();
    if (t.kind == TokenKind::Identifier && is_object_keyword(t.text)) {
      o->children.push_back(object_item());
    } else if (t.is_word("light_source")) {
      next();
      o->lights.push_back(light_block());
    } else {
      break;
    }
  }
  object_modifiers(*o);
  if (o->children.empty() && o->lights.empty())  // POV-Ray warns and renders nothing
    scene_.messages.push_back(o->where.str() + ": warning: an empty " + op + " has nothing to render");
  return o;
}

bool Parser::transform_modifier(Mat4& m) {
  const Token& t = peek();
  if (t.kind != TokenKind::Identifier) return false;
  if (t.text == "translate") {
    next();
    m = translation(vector_expr()) * m;
  } else if (t.text == "rotate") {
    next();
    m = rotation(vector_expr()) * m;
  } else if (t.text == "scale") {
    next();
    Vec3 s = vector_expr();
    for (int i = 0; i < 3; ++i) {
      if (s[i] == 0) {
        scene_.messages.push_back(here().str() + ": warning: scale by 0 in one direction is taken as 1");
        s[i] = 1;
      }
    }
    m = scaling(s) * m;
  } else if (t.text == "matrix") {
    next();
    expect("<");
    ++no_greater_;
    double v[12];
    for (int i = 0; i < 12; ++i) {
      if (i > 0) comma();
      v[i] = float_expr();
    }
    --no_greater_;
    expect(">");
    m = row_matrix(v) * m;
  } else if (t.text == "transform") {
    next();
    m = transform_block() * m;
  } else {
    return false;
  }
  return true;
}

// transform { ... } or transform Id, at the token after `transform`.
Mat4 Parser::transform_block() {
  const Token t = peek();
  if (t.kind == TokenKind::Identifier && !t.is_word("translate")) {
    const Value* v = lookup(t.text);
    if (v) {
      next();
      if (v->type != Value::Type::Transform) fail_at(t, "\"" + t.text + "\" is a " + type_name(v->type) + ", not a transform");
      return v->transform;
    }
  }
  expect("{");
  Mat4 m(1.0);
  for (;;) {
    const Token& u = peek();
    if (u.is("}")) break;
    if (u.is_word("inverse")) {
      next();
      m = glm::inverse(m);
      continue;
    }
    if (u.kind == TokenKind::Identifier) {
      const Value* v = lookup(u.text);
      if (v && v->type == Value::Type::Transform) {
        next();
        m = v->transform * m;
        continue;
      }
    }
    if (!transform_modifier(m)) fail_at(u, "expected a transformation, found " + u.describe());
  }
  expect("}");
  if (std::abs(glm::determinant(m)) < 1e-300) fail("this transform is singular");
  return m;
}

void Parser::object_modifiers(Object& o) {
  int textures = 0;
  for (;;) {
    const Token t = peek();
    if (t.is("}")) {
      next();
      apply_clipping(o);
      return;
    }
    if (t.kind != TokenKind::Identifier) fail_at(t, "expected an object modifier or '}', found " + t.describe());
    Mat4 m(1.0);
    if (transform_modifier(m)) {
      o.transform = m * o.transform;
      continue;
    }
    const std::string& w = t.text;
    if (w == "texture") {
      next();
      auto t = texture_block();
      if (++textures > 1) {
        // A second texture on the object lies on top of the first (a layered texture).
        auto layered = std::make_shared<Texture>();
        layered->where = o.texture->where;
        add_layer(*layered, o.texture);
        add_layer(*layered, t);
        o.texture = layered;
      } else {
        attach_texture(o, t);
      }
    } else if (w == "pigment" || w == "finish" || w == "normal") {
      // Parts of the object's own texture.
      next();
      if (o.texture && !o.texture->pattern.empty()) unsupported("changing a patterned texture's " + w);
      auto tex = std::make_shared<Texture>(o.texture ? *o.texture : *default_texture());
      // A layered texture's pigment, finish or normal is its top layer's (measured on POV-Ray).
      Texture& target = tex->layers.empty() ? *tex : top_layer(*tex);
      const Mat4 undo = &target == tex.get() ? Mat4(1.0) : glm::inverse(target.transform);
      if (w == "pigment") target.pigment = changed_pigment(target.pigment.get(), tex->transform * glm::inverse(undo));
      if (w == "finish") {
        expect("{");
        finish_block(target.finish);
      }
      if (w == "normal") {
        if (auto n = normal_block()) {
          auto moved = std::make_shared<Normal>(*n);
          moved->pattern.transform = undo * moved->pattern.transform;
          target.normal = moved;
        } else {
          target.normal = nullptr;
        }
      }
      if (!o.texture) attach_texture(o, tex);
      else o.texture = tex;
    } else if (w == "interior") {
      next();
      o.interior = interior_block();
    } else if (w == "material") {
      next();
      material_block(o);
    } else if (w == "inverse") {
      next();
      o.inverse = !o.inverse;
    } else if (w == "hollow" || w == "no_shadow" || w == "no_image" || w == "no_reflection" ||
               w == "double_illuminate" || w == "sturm" || w == "open" || w == "no_radiosity" ||
               w == "smooth" || w == "split_union" || w == "cutaway_textures") {
      next();
      bool on = true;
      if (w != "no_shadow" && w != "no_image" && w != "no_reflection" && starts_float(peek()))
        on = float_expr() != 0;
      if (w == "no_shadow") o.no_shadow = true;
      if (w == "no_image") o.no_image = true;
      if (w == "no_reflection") o.no_reflection = true;
      if (w == "open") o.params["open"] = on;
    } else if (w == "bounded_by") {
      // Only a speed-up in POV-Ray; Embree bounds every object itself.
      next();
      expect("{");
      while (!accept("}")) {
        if (peek().is_word("clipped_by")) {
          next();
          continue;
        }
        object_item();
      }
    } else if (w == "clipped_by") {
      next();
      clipped_by(o);
    } else if (w == "photons" || w == "radiosity") {
      // Object-level photon and radiosity settings do nothing without the global ones, which
      // are refused where they are given.
      next();
      skip_block();
    } else if (w == "inside_vector") {
      next();
      vector_expr();
    } else if (w == "hierarchy") {
      next();
      if (peek().kind == TokenKind::Number || peek().is_word("on") || peek().is_word("off")) float_expr();
    } else if (w == "uv_mapping" || w == "interior_texture") {
      unsupported(w);
    } else {
      const Value* v = lookup(w);
      if (v) fail_at(t, "a " + std::string(type_name(v->type)) + " identifier (\"" + w +
                            "\") cannot stand alone in an object; wrap it (texture { " + w + " }, ...)");
      unsupported("\"" + w + "\" in an object");
    }
  }
}

// After `quartic {`, `cubic {`, `poly {` or `polynomial {`: the coefficients in POV-Ray's order
// (x's power from the degree down, then y's, then z's), or polynomial's xyz(i, j, k): value terms.
void Parser::polynomial_body(Object& o, const std::string& keyword) {
  o.type = "polynomial";
  int degree = keyword == "quartic" ? 4 : keyword == "cubic" ? 3 : 0;
  if (degree == 0) {
    const Token at = peek();
    const double d = float_expr();
    if (d != std::floor(d) || d < 2 || d > 35) fail_at(at, "a " + keyword + "'s order must be a whole number 2 to 35");
    if (d > 8) unsupported("a " + keyword + " of order above 8");
    degree = int(d);
    accept(",");
  }
  const size_t n = size_t((degree + 1) * (degree + 2) * (degree + 3) / 6);
  std::vector<double> c(n, 0.0);
  if (keyword == "polynomial") {
    while (accept_word("xyz")) {
      expect("(");
      int e[3];
      for (int a = 0; a < 3; ++a) {
        if (a > 0) comma();
        const Token at = peek();
        const double v = float_expr();
        if (v != std::floor(v) || v < 0) fail_at(at, "a power in xyz( ) must be a whole number 0 or more");
        e[a] = int(v);
      }
      expect(")");
      if (e[0] + e[1] + e[2] > degree) fail("xyz(" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ", " +
                                            std::to_string(e[2]) + ") is of a higher order than the polynomial's");
      expect(":");
      // The term's place in POV-Ray's order.
      size_t index = 0;
      for (int i = degree; i >= 0; --i)
        for (int j = degree - i; j >= 0; --j)
          for (int k = degree - i - j; k >= 0; --k, ++index)
            if (i == e[0] && j == e[1] && k == e[2]) c[index] = float_expr();
      accept(",");
    }
  } else {
    const Token at = peek();
    c = number_list();
    if (c.size() != n)
      fail_at(at, "a " + keyword + " of order " + std::to_string(degree) + " takes " + std::to_string(n) +
                      " coefficients, not " + std::to_string(c.size()));
  }
  o.params["degree"] = degree;
  o.params["coefficients"] = c;
}

// After `text {`: ttf "FONT" "STRING" thickness, <offset>, or `internal N` for one of the four
// fonts POV-Ray 3.7 carries (the same files its include folder holds).
void Parser::text_body(Object& o) {
  o.type = "text";
  std::string font;
  const Token at = peek();
  if (accept_word("internal")) {
    static const char* const kInternal[] = {"povlogo.ttf", "timrom.ttf", "cyrvetic.ttf", "crystal.ttf"};
    const double n = float_expr();
    font = kInternal[n >= 0 && n < 4 ? int(n) : 0];  // out of range: font 0, as documented
  } else {
    if (!accept_word("ttf")) fail_at(at, "expected ttf \"FONT\" or internal N in the text, found " + at.describe());
    font = string_expr();
  }
  comma();
  std::filesystem::path found = find_file(font);
  // A name without its extension is found as POV-Ray finds it, with .ttf or .ttc added.
  for (const char* ext : {".ttf", ".ttc"})
    if (found.empty() && std::filesystem::path(font).extension().empty()) found = find_file(font + ext);
  if (found.empty())
    fail_at(at, "cannot find the font \"" + font + "\" beside the scene or in the include folders");
  if (const std::string problem = read_scope_problem(found); !problem.empty())
    fail_at(at, "cannot read the font \"" + font + "\": " + problem);
  scene_.inputs.push_back(found);
  o.params["font"] = std::filesystem::absolute(found).string();
  o.params["text"] = string_expr();
  comma();
  o.params["thickness"] = float_expr();
  comma();
  o.params["offset"] = json_vec(vector_expr());
}

// A box around a quadric becomes the quadric's own bounds (exact); anything else is kept as
// clippers in the object's space as it is now, so that the object's later transforms move them
// too and its earlier ones do not, and becomes a clip CSG when the object ends.
void Parser::clipped_by(Object& o) {
  expect("{");
  std::vector<std::shared_ptr<const Object>> clippers;
  while (!accept("}")) {
    const Token t = peek();
    if (t.kind != TokenKind::Identifier || !is_object_keyword(t.text))
      fail_at(t, "expected an object in clipped_by, found " + t.describe());
    clippers.push_back(object_item());
  }
  if (clippers.empty()) return;
  const auto& b = clippers.front();
  if ((o.type == "quadric" || o.type == "polynomial") && clippers.size() == 1 && o.clipped_by.empty() &&
      b->type == "box" && b->transform == Mat4(1.0) && !b->texture && o.transform == Mat4(1.0)) {
    o.params["bounds_min"] = b->params["min"];  // both in the quadric's own space
    o.params["bounds_max"] = b->params["max"];
    return;
  }
  const Mat4 to_object = glm::inverse(o.transform);
  for (const auto& c : clippers) {
    auto placed = std::make_shared<Object>(*c);
    placed->transform = to_object * c->transform;
    o.clipped_by.push_back(placed);
  }
}

// At the end of an object clipped by others: the object becomes a clip CSG of itself and its
// clippers, which takes over its transform, texture and interior.
void Parser::apply_clipping(Object& o) {
  if (o.clipped_by.empty()) return;
  auto inner = std::make_shared<Object>(o);
  inner->clipped_by.clear();
  inner->transform = Mat4(1.0);
  inner->texture = nullptr;
  inner->interior.reset();
  inner->inverse = inner->no_shadow = inner->no_image = inner->no_reflection = false;
  inner->lights.clear();
  Object clip;
  clip.type = "clip";
  clip.where = o.where;
  clip.children.push_back(inner);
  for (const auto& c : o.clipped_by) clip.children.push_back(c);
  clip.lights = o.lights;
  clip.transform = o.transform;
  clip.texture = o.texture;
  clip.texture_to_object = o.texture_to_object;
  clip.interior = o.interior;
  clip.inverse = o.inverse;
  clip.no_shadow = o.no_shadow;
  clip.no_image = o.no_image;
  clip.no_reflection = o.no_reflection;
  o = std::move(clip);
}

void Parser::skip_block() {
  expect("{");
  skip_to_close();
}

// After a '{': reads up to its '}'.
void Parser::skip_to_close() {
  for (int depth = 1; depth > 0;) {
    const Token t = next();
    if (t.kind == TokenKind::End) fail("this block is never closed");
    if (t.is("{")) ++depth;
    if (t.is("}")) --depth;
  }
}

}  // namespace glint::pov
