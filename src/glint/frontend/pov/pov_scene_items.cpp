// The scene's top level: camera, light sources, global settings, background and sky
// (docs/povray_import.md, "Scene").
#include "glint/frontend/pov/pov_parser.h"

#include <sstream>

namespace glint::pov {

void Parser::top_level_item() {
  const Token t = peek();
  const size_t depth = frames_.size();
  const Frame saved = frames_.back();
  const size_t scopes = scopes_.size();
  try {
    if (t.kind != TokenKind::Identifier) fail_at(t, "expected a scene item, found " + t.describe());
    const std::string& w = t.text;
    if (w == "declare" || w == "local" || w == "default" || w == "include" || w == "version") {
      // POV-Ray 1 and 2 wrote these without '#'; 3.7 still reads them.
      Token d = next();
      d.kind = TokenKind::Directive;
      directive(d);
    } else if (is_object_keyword(w)) {
      auto o = object_item();
      if (!o->texture && default_texture_) {  // the #default texture in force where it was made
        auto textured = std::make_shared<Object>(*o);
        textured->texture = default_texture_;
        textured->texture_to_object = glm::inverse(o->transform);
        o = textured;
      }
      scene_.objects.push_back(o);
    } else if (w == "camera") {
      next();
      scene_.camera = camera_block();
    } else if (w == "light_source") {
      next();
      scene_.lights.push_back(light_block());
    } else if (w == "global_settings") {
      next();
      global_settings();
    } else if (w == "background") {
      next();
      background();
    } else if (w == "sky_sphere") {
      next();
      sky_sphere();
    } else if (w == "fog") {
      next();
      fog();
    } else if (w == "rainbow" || w == "media" || w == "photons" || w == "radiosity") {
      unsupported(w);
    } else if (lookup(w)) {
      fail_at(t, "\"" + w + "\" cannot stand alone at the top level; use object { " + w + " } (or camera, light_source...)");
    } else {
      fail_at(t, "expected a scene item (an object, camera, light_source, ...), found " + t.describe());
    }
  } catch (const Unsupported& e) {
    if (!options_.lenient) throw;
    // Lenient: say what is dropped and go on after the item. Only an item that starts in the
    // scene's own text can be skipped cleanly.
    while (frames_.size() > depth) pop_frame();
    scopes_.resize(scopes);
    frames_.back() = saved;
    no_greater_ = 0;
    scene_.messages.push_back(e.where().str() + ": warning: " + e.message() + " (dropped: --pov-lenient)");
    raw_next();
    if (raw_peek().is("{")) skip_balanced();
  }
}

void Parser::skip_balanced() {
  int depth = 0;
  do {
    const Token t = raw_next();
    if (t.kind == TokenKind::End) return;
    if (t.is("{")) ++depth;
    if (t.is("}")) --depth;
  } while (depth > 0);
}

void Parser::drop(const std::string& feature) {
  if (!options_.lenient) unsupported(feature);
  scene_.messages.push_back(here().str() + ": warning: " + feature + " is not supported yet (dropped: --pov-lenient)");
}

// After a block's '{': skips to its '}' (lenient) or refuses the feature.
void Parser::drop_block_or_refuse(const SourceLocation& where, const std::string& feature) {
  if (!options_.lenient) throw Unsupported(where, feature + " is not supported yet");
  scene_.messages.push_back(where.str() + ": warning: " + feature + " is not supported yet (dropped: --pov-lenient)");
  skip_to_close();
}

Camera Parser::camera_block() {
  expect("{");
  Camera c;
  c.where = here();
  if (const auto v = base_value(Value::Type::Camera)) c = *v->camera;
  for (;;) {
    const Token k = peek();
    if (k.is("}")) break;
    Mat4 m(1.0);
    if (transform_modifier(m)) {
      c.transform = m * c.transform;
      continue;
    }
    next();
    const std::string& w = k.text;
    if (w == "perspective" || w == "orthographic" || w == "fisheye" || w == "ultra_wide_angle" || w == "panoramic" ||
        w == "spherical") {
      c.kind = w;
    } else if (w == "cylinder") {
      c.kind = w;
      const double type = float_expr();
      if (type != 1 && type != 2 && type != 3 && type != 4) fail_at(k, "the cylinder camera's type must be 1, 2, 3 or 4");
      c.cylinder_type = int(type);
    } else if (w == "omnimax" || w == "mesh_camera") {
      unsupported("the " + w + " camera");
    } else if (w == "location") {
      c.location = vector_expr();
    } else if (w == "look_at") {
      c.look_at = vector_expr();
    } else if (w == "right") {
      c.right = vector_expr();
      c.right_or_up_given = true;
    } else if (w == "up") {
      c.up = vector_expr();
      c.right_or_up_given = true;
    } else if (w == "direction") {
      c.direction = vector_expr();
    } else if (w == "sky") {
      c.sky = vector_expr();
    } else if (w == "angle") {
      c.angle = float_expr();
      if (accept(",")) c.vertical_angle = float_expr();  // POV-Ray uses it for spherical cameras only
    } else if (w == "aperture") {
      c.aperture = float_expr();
    } else if (w == "focal_point") {
      c.focal_point = vector_expr();
    } else if (w == "blur_samples") {
      float_expr();
      if (accept(",")) float_expr();
    } else if (w == "confidence" || w == "variance") {
      float_expr();
    } else if (w == "normal") {
      if (normal_block()) unsupported("a camera's normal pattern");
    } else {
      fail_at(k, "expected a camera item or '}', found " + k.describe());
    }
  }
  expect("}");
  return c;
}

std::shared_ptr<const Light> Parser::light_block() {
  expect("{");
  auto l = std::make_shared<Light>();
  l->where = here();
  if (const auto v = base_value(Value::Type::Light)) {
    *l = *v->light;
  } else {
    l->location = vector_expr();
    accept(",");
    l->color = color_expr();
  }
  for (;;) {
    const Token k = peek();
    if (k.is("}")) break;
    Mat4 m(1.0);
    if (transform_modifier(m)) {
      l->transform = m * l->transform;
      continue;
    }
    next();
    const std::string& w = k.text;
    if (w == "color" || w == "colour") {
      l->color = color_expr();  // the rest of the colour
    } else if (w == "spotlight") {
      l->kind = "spotlight";
    } else if (w == "point_at") {
      l->point_at = vector_expr();
    } else if (w == "radius") {
      l->radius = float_expr();
    } else if (w == "falloff") {
      l->falloff = float_expr();
    } else if (w == "tightness") {
      l->tightness = float_expr();
    } else if (w == "parallel") {
      l->parallel = true;
    } else if (w == "shadowless") {
      l->shadowless = true;
    } else if (w == "fade_distance") {
      l->fade_distance = float_expr();
    } else if (w == "fade_power") {
      l->fade_power = float_expr();
    } else if (w == "media_attenuation") {
      l->media_attenuation = optional_switch();
    } else if (w == "media_interaction") {
      optional_switch();
    } else if (w == "photons") {
      skip_block();
    } else if (w == "area_light") {
      l->axis1 = vector_expr();
      comma();
      l->axis2 = vector_expr();
      comma();
      l->size1 = grid_count(w);
      comma();
      l->size2 = grid_count(w);
    } else if (w == "adaptive") {
      const double a = float_expr();
      if (!(a >= 0)) fail("adaptive must not be negative");
      l->adaptive = int(std::min(a, 100.0));  // beyond the finest grid, more levels change nothing
    } else if (w == "jitter") {
      l->jitter = true;
    } else if (w == "circular") {
      l->circular = true;
    } else if (w == "orient") {
      l->orient = true;
    } else if (w == "area_illumination") {
      l->area_illumination = optional_switch();
    } else if (w == "looks_like") {
      expect("{");
      const Token t = peek();
      if (t.kind == TokenKind::Identifier && is_object_keyword(t.text)) l->looks_like = object_item();
      else if (const auto v = base_value(Value::Type::Object)) l->looks_like = v->object;
      else fail_at(t, "expected an object in looks_like, found " + t.describe());
      expect("}");
    } else if (w == "projected_through" || w == "cylinder") {
      unsupported(w + " in a light_source");
    } else {
      fail_at(k, "expected a light_source item or '}', found " + k.describe());
    }
  }
  expect("}");
  return l;
}

// A light grid's count of points along one axis.
int Parser::grid_count(const std::string& keyword) {
  const double n = float_expr();
  if (!(n >= 1 && n <= 1024)) {
    std::ostringstream found;
    found << n;
    fail(keyword + " needs 1 to 1024 points along each axis, found " + found.str());
  }
  return int(n);
}

// An optional on/off after a keyword (a number, or a boolean word): on when left out.
bool Parser::optional_switch() {
  const Token& b = peek();
  if (b.kind == TokenKind::Number || b.is_word("on") || b.is_word("off") || b.is_word("true") ||
      b.is_word("false") || b.is_word("yes") || b.is_word("no"))
    return float_expr() != 0;
  return true;
}

void Parser::global_settings() {
  expect("{");
  for (;;) {
    const Token k = next();
    if (k.is("}")) return;
    const std::string& w = k.text;
    if (w == "assumed_gamma") {
      scene_.assumed_gamma = float_expr();
    } else if (w == "max_trace_level") {
      scene_.max_trace_level = int(float_expr());
    } else if (w == "adc_bailout") {
      scene_.adc_bailout = float_expr();
    } else if (w == "ambient_light") {
      const Color5 c = color_expr();
      scene_.ambient_light = Vec3(c[0], c[1], c[2]);
    } else if (w == "number_of_waves") {
      const Token at = peek();
      const double n = float_expr();
      if (!(n >= 1)) fail_at(at, "number_of_waves must be at least 1");
      if (n > 10) unsupported("number_of_waves above 10 (glint has measured POV-Ray's first ten wave sources)");
      scene_.number_of_waves = int(n);
    } else if (w == "max_intersections" || w == "noise_generator" || w == "hf_gray_16" || w == "mm_per_unit") {
      if (peek().kind == TokenKind::Number || peek().is("(") || peek().kind == TokenKind::Identifier) float_expr();
    } else if (w == "charset") {
      next();
    } else if (w == "irid_wavelength") {
      color_expr();
    } else if (w == "radiosity" || w == "photons" || w == "subsurface") {
      const SourceLocation where = here();
      expect("{");
      drop_block_or_refuse(where, "global_settings " + w);
    } else {
      fail_at(k, "expected a global setting or '}', found " + k.describe());
    }
  }
}

// fog { fog_type, distance, COLOR, fog_offset, fog_alt, up, transformations (which turn up) }.
// Turbulence stirs the fog with POV-Ray's own noise, which glint does not repeat: refused.
void Parser::fog() {
  FogBlock f;
  f.where = here();
  expect("{");
  for (;;) {
    const Token k = peek();
    if (k.is("}")) break;
    Mat4 m(1.0);
    if (transform_modifier(m)) {  // translations do not move heights (the up vector only turns)
      f.up = Vec3(m * glm::dvec4(f.up, 0.0));
      continue;
    }
    const std::string& w = k.text;
    if (k.kind == TokenKind::Identifier && (w == "fog_type" || w == "distance" || w == "fog_offset" || w == "fog_alt" ||
                                            w == "up" || w == "turbulence" || w == "turb_depth" || w == "omega" ||
                                            w == "lambda" || w == "octaves")) {
      next();
      if (w == "fog_type") {
        const double type = float_expr();
        if (type != 1 && type != 2) fail_at(k, "fog_type must be 1 (constant) or 2 (ground)");
        f.ground = type == 2;
      } else if (w == "distance") {
        f.distance = float_expr();
      } else if (w == "fog_offset") {
        f.offset = float_expr();
      } else if (w == "fog_alt") {
        f.altitude = float_expr();
      } else if (w == "up") {
        f.up = vector_expr();
      } else if (w == "turbulence") {
        if (vector_expr() != Vec3(0.0)) unsupported("fog turbulence");
      } else {
        float_expr();  // turbulence's own parameters, which change nothing without it
      }
    } else {
      f.color = color_expr();
    }
  }
  expect("}");
  if (f.distance < 0 || f.altitude < 0) fail_at(peek(), "a fog's distance and fog_alt must not be negative");
  if (!(glm::length(f.up) > 0)) fail_at(peek(), "a fog's up vector must not be zero");
  if (f.distance > 0) scene_.fogs.push_back(f);
}

void Parser::background() {
  expect("{");
  scene_.background = color_expr();
  expect("}");
}

// A sky_sphere is glint's background: a plain colour, or a pattern evaluated at the unit
// direction (POV-Ray's sky sphere is centred on the camera, radius 1), its transforms kept.
void Parser::sky_sphere() {
  const SkySphere sky = sky_sphere_block();
  if (sky.pigments.empty()) return;
  if (sky.pigments.size() == 1 && sky.pigments[0]->pattern.empty()) {
    scene_.background = sky.pigments[0]->color;
    scene_.sky_pigments.clear();
    return;
  }
  scene_.sky_pigments = sky.pigments;
  scene_.sky_transform = sky.transform;
}

// At '{' after `sky_sphere`: a declared sky_sphere to start from, pigment, transforms.
SkySphere Parser::sky_sphere_block() {
  const SourceLocation where = here();
  expect("{");
  SkySphere sky;
  if (const auto v = base_value(Value::Type::SkySphere)) sky = *v->sky_sphere;
  for (;;) {
    Mat4 m(1.0);
    if (transform_modifier(m)) {
      sky.transform = m * sky.transform;
      continue;
    }
    const Token k = next();
    if (k.is("}")) break;
    if (k.is_word("pigment")) {
      auto pigment = std::make_shared<Pigment>(*pigment_block());
      if (pigment->where.file.empty()) pigment->where = where;
      // Transforms given before the pigment turn it too: it is placed in the sky's frame.
      pigment->transform = glm::inverse(sky.transform) * pigment->transform;
      sky.pigments.push_back(pigment);  // each over the ones before
    } else if (k.is_word("emission")) {
      color_expr();
    } else {
      fail_at(k, "expected pigment or a transformation in sky_sphere, found " + k.describe());
    }
  }
  return sky;
}

}  // namespace glint::pov
