// POV-Ray's blob, read into glint's blob shape (plugins/shapes/blob.cpp): its sphere, cylinder
// and old-style components with their strengths and own transforms, and the threshold. Each
// component adds s (1 - (d / R)^2)^2 inside its radius: POV-Ray's documentation names only the
// fall-off to zero at R; this one is measured, a sphere component's surface lying at
// R sqrt(1 - sqrt(t / s)) to the pixel for four strengths and thresholds.
#include "glint/frontend/pov/pov_parser.h"

namespace glint::pov {

void Parser::blob_body(Object& o) {
  o.type = "blob";
  Json spheres = Json::array(), cylinders = Json::array(), sphere_frames = Json::array(),
       cylinder_frames = Json::array();
  double threshold = 1;
  bool framed = false;
  for (;;) {
    const Token k = peek();
    if (k.is_word("threshold")) {
      next();
      threshold = float_expr();
      if (!(threshold > 0)) fail_at(k, "a blob's threshold must be above 0");
      continue;
    }
    const bool cylinder = k.is_word("cylinder"), component = k.is_word("component");
    if (!k.is_word("sphere") && !cylinder && !component) break;
    next();
    Vec3 a(0.0), b(0.0);
    double radius = 0, strength = 0;
    Mat4 frame(1.0);
    if (component) {  // component Strength, Radius, <Center>
      strength = float_expr();
      comma();
      radius = float_expr();
      comma();
      a = vector_expr();
    } else {
      expect("{");
      a = vector_expr();
      comma();
      if (cylinder) {
        b = vector_expr();
        comma();
      }
      radius = float_expr();
      comma();
      accept_word("strength");
      strength = float_expr();
      for (;;) {
        const Token m = peek();
        if (m.is("}")) break;
        Mat4 step(1.0);
        if (transform_modifier(step)) {
          frame = step * frame;
          continue;
        }
        if (m.is_word("texture") || m.is_word("pigment") || m.is_word("normal") || m.is_word("finish"))
          unsupported("a blob component's own texture");
        fail_at(m, "expected a transformation or '}' in the blob component, found " + m.describe());
      }
      expect("}");
    }
    if (!(radius > 0)) fail_at(k, "a blob component's radius must be above 0");
    if (cylinder && a == b) fail_at(k, "a blob cylinder's ends must differ");
    Json& list = cylinder ? cylinders : spheres;
    for (const double v : {a.x, a.y, a.z}) list.push_back(v);
    if (cylinder)
      for (const double v : {b.x, b.y, b.z}) list.push_back(v);
    list.push_back(radius);
    list.push_back(strength);
    Json m = Json::array();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m.push_back(frame[c][r]);  // column by column, as glm keeps it
    (cylinder ? cylinder_frames : sphere_frames).push_back(m);
    framed = framed || frame != Mat4(1.0);
  }
  if (spheres.empty() && cylinders.empty()) fail("a blob needs at least one component");
  o.params["threshold"] = threshold;
  if (!spheres.empty()) o.params["spheres"] = spheres;
  if (!cylinders.empty()) o.params["cylinders"] = cylinders;
  if (framed) {
    Json frames = sphere_frames;
    for (const Json& f : cylinder_frames) frames.push_back(f);
    o.params["frames"] = frames;  // spheres first, as glint's blob orders them
  }
}

}  // namespace glint::pov
