// What a .pov file describes, written as a glint scene document (docs/povray_import.md,
// "Mapping"). POV-Ray is left-handed and glint right-handed: every point and direction is
// mirrored in z (S = diag(1, 1, -1)), every matrix M becomes S M S, and the image is the same.
#include "glint/frontend/pov_scene.h"

#include "glint/frontend/pov/pov_parser.h"
#include "glint/frontend/pov/pov_transforms.h"
#include "glint/math/transform.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace glint {

namespace fs = std::filesystem;

bool is_pov_path(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".pov";
}

std::vector<fs::path> standard_pov_include_dirs() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("GLINT_POV_INCLUDE"); env && *env) candidates.emplace_back(env);
  candidates.insert(candidates.end(), {"/usr/share/povray-3.7/include", "/usr/local/share/povray-3.7/include",
                                       "/usr/share/povray/include"});
  std::vector<fs::path> out;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_directory(c, ec)) out.push_back(c);
  }
  return out;
}

std::vector<fs::path> standard_pov_read_roots() {
  std::vector<fs::path> roots = standard_pov_include_dirs();
  // Debian links the include folder's fonts to /usr/share/fonts: the folders of its links' targets.
  for (size_t i = 0, n = roots.size(); i < n; ++i) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(roots[i], ec)) {
      if (!entry.is_symlink(ec)) continue;
      const fs::path target = fs::weakly_canonical(entry.path(), ec).parent_path();
      if (!ec && std::find(roots.begin(), roots.end(), target) == roots.end()) roots.push_back(target);
    }
  }
  return roots;
}

namespace {

using pov::Object;
using pov::Unsupported;

constexpr double kUnboundedQuadric = 1e7;  // half the side of an unclipped quadric's box
// glint's bump strength per unit of a bumps normal's amount: the noise height's slope then spreads
// as POV-Ray's bumps tilt the normal (the standard deviation of the diffuse shading of a plane lit
// at 45 degrees, measured on both renderers; docs/povray_model.md section 6).
constexpr double kBumpsSlope = 0.82;

Vec3 mirror(const Vec3& v) { return {v.x, v.y, -v.z}; }
Mat4 mirror(const Mat4& m) {
  const Mat4 s = pov::scaling({1, 1, -1});
  return s * m * s;
}
Json vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }
Vec3 vec_of(const Json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }
Json rgb(const pov::Color5& c) {
  if (c[0] == c[1] && c[1] == c[2]) return c[0];
  return Json::array({c[0], c[1], c[2]});
}
Json rgb(const Vec3& c) {
  if (c.x == c.y && c.y == c.z) return c.x;
  return vec(c);
}

// glint's "matrix" transform step: 16 numbers row by row (glm stores columns).
Json matrix_steps(const Mat4& m) {
  if (m == Mat4(1.0)) return Json::array();
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) rows.push_back(m[c][r]);
  // POV-Ray's transforms are affine: a last row off by rounding in products is (0, 0, 0, 1).
  for (const double v : {0.0, 0.0, 0.0, 1.0}) rows.push_back(v);
  return Json::array({Json{{"matrix", rows}}});
}

// A uniform scale s > 0 and nothing else; 0 when it is not one.
double uniform_scale(const Mat4& m) {
  const double s = m[0][0];
  const double tol = 1e-9 * std::max(1.0, std::abs(s));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      const double want = r != c ? 0.0 : (r == 3 ? 1.0 : s);
      if (std::abs(m[c][r] - want) > tol) return 0;
    }
  return s > 0 ? s : 0;
}

class Writer {
 public:
  Writer(const pov::ParsedScene& scene, int width, int height, bool lenient)
      : scene_(scene), width_(width), height_(height), lenient_(lenient) {}

  Json write() {
    Json root = Json::object();
    root["film"] = {{"width", width_}, {"height", height_}, {"spp", 1}};
    root["integrator"] = {{"type", "whitted"},
                          {"max_depth", std::clamp(scene_.max_trace_level, 1, 256)},
                          {"cutoff", std::max(0.0, scene_.adc_bailout)}};
    root["background"] = rgb(scene_.background);
    if (!scene_.sky_pigments.empty()) or_drop([&] { root["background"] = sky(); });
    root["ambient_light"] = rgb(scene_.ambient_light);
    if (!scene_.fogs.empty()) {
      root["fog"] = Json::array();
      for (const pov::FogBlock& f : scene_.fogs) {
        Json layer{{"color", rgb(f.color)}, {"distance", f.distance}};
        if (f.color[3] != 0) layer["filter"] = f.color[3];
        if (f.color[4] != 0) layer["transmit"] = f.color[4];
        if (f.ground)
          layer.update({{"type", "ground"}, {"offset", f.offset}, {"altitude", f.altitude}, {"up", vec(mirror(f.up))}});
        root["fog"].push_back(layer);
      }
    }
    root["camera"] = camera();
    locate("/camera", scene_.camera ? scene_.camera->where : SourceLocation{});
    lights_ = Json::array();
    shapes_ = Json::array();
    materials_ = Json::object();
    for (const auto& l : scene_.lights) or_drop([&] { light(*l, Mat4(1.0)); });
    for (const auto& o : scene_.objects) or_drop([&] { top_level(*o, Mat4(1.0), nullptr, Mat4(1.0), std::nullopt); });
    root["materials"] = materials_;
    root["shapes"] = shapes_;
    root["lights"] = lights_;
    if (scene_.assumed_gamma && std::abs(*scene_.assumed_gamma - 1) > 1e-9)
      warnings.push_back("assumed_gamma " + std::to_string(*scene_.assumed_gamma) +
                         ": POV-Ray works on these colours in a gamma space; glint reads them as linear light");
    else if (!scene_.assumed_gamma && scene_.version < 3.7)
      warnings.push_back("a scene for POV-Ray " + std::to_string(scene_.version).substr(0, 3) +
                         " without assumed_gamma: POV-Ray writes its colours without gamma handling; glint reads "
                         "them as linear light");
    return root;
  }

  // The sky_sphere's pigments, each over the ones below it and the lowest over the background,
  // through their filter and transmit.
  Json sky() {
    Json result = rgb(scene_.background);
    for (const auto& p : scene_.sky_pigments) {
      const Json color = pigment(p.get(), scene_.sky_transform, p->where);
      if (!is_clear(p.get())) {
        result = color;
        continue;
      }
      result = {{"type", "layer"},
                {"color", color},
                {"opacity", pigment(p.get(), scene_.sky_transform, p->where, Channel::Opacity)},
                {"transmit", pigment(p.get(), scene_.sky_transform, p->where, Channel::Transmit)},
                {"under", result}};
    }
    return result;
  }

  std::vector<std::pair<std::string, SourceLocation>> locations;  // JSON pointer, outermost first
  std::vector<std::string> warnings;

 private:
  // Writes one top-level item; lenient, an item glint cannot translate is dropped with a warning.
  template <class F>
  void or_drop(F write_item) {
    const size_t shapes = shapes_.size(), lights = lights_.size(), located = locations.size();
    try {
      write_item();
    } catch (const Unsupported& e) {
      if (!lenient_) throw;
      shapes_.erase(shapes_.begin() + long(shapes), shapes_.end());
      lights_.erase(lights_.begin() + long(lights), lights_.end());
      locations.resize(located);
      warnings.push_back(e.where().str() + ": warning: " + e.message() + " (dropped: --pov-lenient)");
    }
  }

  void locate(const std::string& pointer, const SourceLocation& where) {
    if (!where.file.empty()) locations.emplace_back(pointer, where);
  }

  // ---- camera (docs/povray_model.md section 1)
  Json camera() {
    const pov::Camera c = scene_.camera.value_or(pov::Camera{});
    const bool orthographic = c.kind == "orthographic";
    const bool wide = !orthographic && c.kind != "perspective";
    Vec3 d = c.direction, r = c.right, u = c.up;
    if (c.angle && !wide) {
      if (!(*c.angle > 0 && *c.angle < 180)) throw SceneError(c.where, "camera angle must be in (0, 180)");
      d = glm::normalize(d) * glm::length(r) / (2 * std::tan(radians(*c.angle) / 2));
    }
    if (c.look_at) {
      // Left-handed only where U x D points along R: with U along D (up z and the default
      // direction z) POV-Ray mirrors the image (measured: objects/prism3a.pov).
      const double h = glm::dot(glm::cross(u, d), r) > 0 ? 1.0 : -1.0;
      const Vec3 view = *c.look_at - c.location;
      if (glm::length(view) == 0) throw SceneError(c.where, "the camera's look_at is its location");
      const Vec3 dh = glm::normalize(view);
      Vec3 side = glm::cross(c.sky, dh);
      if (glm::length(side) < 1e-12) {
        // Looking along the sky, POV-Ray keeps the right vector's direction (section 1).
        side = h * (r - glm::dot(r, dh) * dh);
        if (glm::length(side) < 1e-12 * glm::length(r))
          throw SceneError(c.where, "the camera looks along both its sky and its right vector");
      }
      r = glm::normalize(side) * glm::length(r) * h;
      u = glm::normalize(glm::cross(dh, glm::normalize(side))) * glm::length(u);
      d = dh * glm::length(d);
    }
    // Section 1: an orthographic camera sees |right| by |up|, or, without them or with an angle,
    // what the perspective camera sees on the plane through look_at.
    if (orthographic && (!c.right_or_up_given || c.angle)) {
      if (!c.look_at)
        throw Unsupported(c.where, "an orthographic camera sized by its angle or direction without look_at is not "
                                   "supported yet");
      const double scale = glm::length(*c.look_at - c.location) / glm::length(d);
      r *= scale;
      u *= scale;
    }
    const Vec3 loc = pov::apply_point(c.transform, c.location);
    d = pov::apply_vector(c.transform, d);
    r = pov::apply_vector(c.transform, r);
    u = pov::apply_vector(c.transform, u);
    if (glm::length(d) == 0 || glm::length(r) == 0 || glm::length(u) == 0)
      throw SceneError(c.where, "the camera's direction, right and up must not be zero");
    if (glm::length(glm::cross(r, u)) < 1e-12 * glm::length(r) * glm::length(u))
      throw SceneError(c.where, "the camera's right and up are parallel");
    if (std::abs(glm::dot(glm::cross(r, u), d)) < 1e-9 * glm::length(r) * glm::length(u) * glm::length(d))
      throw SceneError(c.where, "the camera's direction lies in the plane of its right and up");
    if (wide) return wide_angle_camera(c, loc, d, r, u);
    const double tol = 1e-6;
    const bool square = std::abs(glm::dot(glm::normalize(d), glm::normalize(r))) <= tol &&
                        std::abs(glm::dot(glm::normalize(d), glm::normalize(u))) <= tol &&
                        std::abs(glm::dot(glm::normalize(r), glm::normalize(u))) <= tol;
    Json j = {{"type", orthographic ? "orthographic" : "pinhole"}, {"position", vec(mirror(loc))},
              {"look_at", vec(mirror(loc + d))}};
    if (square && !orthographic && glm::dot(glm::cross(u, d), r) > 0) {
      j["up"] = vec(mirror(u));
      j["fov"] = 2 * std::atan(glm::length(u) / (2 * glm::length(d))) * 180 / kPi;
      j["aspect"] = glm::length(r) / glm::length(u);
    } else {
      // Oblique or mirror-image frames, and every orthographic view, go as the vectors themselves.
      j["image_right"] = vec(mirror(r));
      j["image_up"] = vec(mirror(u));
    }
    if (c.aperture > 0) {
      if (orthographic) throw Unsupported(c.where, "focal blur with an orthographic camera is not supported yet");
      j["type"] = "thin_lens";
      j["aperture_radius"] = c.aperture / 4;  // section 1: the lens radius is aperture/4
      j["focus_distance"] = c.focal_point ? glm::length(pov::apply_point(c.transform, *c.focal_point) - loc)
                                          : glm::length(d);
    }
    return j;
  }

  // Section 1: the wide-angle projections take their frame as it is and measure the image in
  // their own angle (90 degrees unless given; spherical 360 by half that).
  Json wide_angle_camera(const pov::Camera& c, const Vec3& loc, const Vec3& d, const Vec3& r, const Vec3& u) {
    if (c.aperture > 0) throw Unsupported(c.where, "focal blur with the " + c.kind + " camera is not supported yet");
    const double angle = c.angle.value_or(c.kind == "spherical" ? 360.0 : 90.0);
    const double vertical = c.vertical_angle.value_or(angle / 2);
    for (const double a : {angle, vertical})
      if (!(a > 0 && a <= 360)) throw SceneError(c.where, "the " + c.kind + " camera's angle must be in (0, 360]");
    Json j = {{"type", c.kind},
              {"position", vec(mirror(loc))},
              {"look_at", vec(mirror(loc + d))},
              {"image_right", vec(mirror(r))},
              {"image_up", vec(mirror(u))}};
    if (c.kind != "panoramic") j["angle"] = angle;
    if (c.kind == "spherical") j["vertical_angle"] = vertical;
    if (c.kind == "cylinder") {
      j["axis"] = c.cylinder_type % 2 ? "vertical" : "horizontal";
      j["eye"] = c.cylinder_type <= 2 ? "fixed" : "moving";
    }
    return j;
  }

  // ---- lights (section 2)
  void light(const pov::Light& l, const Mat4& parent) {
    const Mat4 m = parent * l.transform;
    const Vec3 at = pov::apply_point(m, l.location);
    const Vec3 target = pov::apply_point(m, l.point_at);
    if (l.fade_power > 0 && l.fade_distance != 0)
      throw Unsupported(l.where, "light fade_distance and fade_power are not supported yet");
    if (l.media_attenuation && !scene_.fogs.empty())
      throw Unsupported(l.where, "media_attenuation (light dimmed by the fog) is not supported yet");
    if (l.color[0] < 0 || l.color[1] < 0 || l.color[2] < 0)
      throw Unsupported(l.where, "a light of negative colour (light taken away) is not supported yet");
    Json j;
    const Json color = rgb(pov::Color5{l.color[0], l.color[1], l.color[2], 0, 0});
    if (l.parallel) {
      if (l.kind == "spotlight") throw Unsupported(l.where, "a parallel spotlight is not supported yet");
      if (l.shadowless) throw Unsupported(l.where, "a shadowless parallel light is not supported yet");
      if (glm::length(target - at) == 0) throw SceneError(l.where, "a parallel light's point_at is its location");
      j = {{"type", "directional"}, {"direction", vec(mirror(target - at))}, {"color", color}};
    } else if (l.kind == "spotlight") {
      if (glm::length(target - at) == 0) throw SceneError(l.where, "a spotlight's point_at is its location");
      j = {{"type", "spot"},
           {"position", vec(mirror(at))},
           {"direction", vec(mirror(target - at))},
           {"inner_angle", std::clamp(std::min(l.radius, l.falloff), 0.0, 180.0)},
           {"outer_angle", std::clamp(l.falloff, 0.0, 180.0)},
           {"tightness", l.tightness},
           {"color", color},
           {"shadows", !l.shadowless}};
    } else {
      j = {{"type", "point"}, {"position", vec(mirror(at))}, {"color", color}, {"shadows", !l.shadowless}};
    }
    if (l.shadowless)
      warnings.push_back(l.where.str() + ": warning: a shadowless light: POV-Ray gives it no highlights, glint does");
    if (l.size1 * l.size2 > 1) area_light(l, m, j);
    locate("/lights/" + std::to_string(lights_.size()), l.where);
    lights_.push_back(std::move(j));
    if (l.looks_like) {
      // Drawn at the light and moved with it; it casts no shadow (POV-Ray's implied no_shadow).
      const bool outer = no_shadow_;
      no_shadow_ = true;
      top_level(*l.looks_like, m * glm::translate(Mat4(1.0), l.location), nullptr, Mat4(1.0), std::nullopt);
      no_shadow_ = outer;
    }
  }

  // POV-Ray's area_light onto the point or spot light's area parameters.
  void area_light(const pov::Light& l, const Mat4& m, Json& j) {
    if (l.parallel) throw Unsupported(l.where, "a parallel area light is not supported yet");
    Vec3 a1 = pov::apply_vector(m, l.axis1), a2 = pov::apply_vector(m, l.axis2);
    bool circular = l.circular;
    if (l.orient) {
      // POV-Ray mends these two itself, with a warning; the lengths are made equal here by their mean.
      if (!circular) warnings.push_back(l.where.str() + ": warning: orient needs circular; circular is turned on");
      circular = true;
      const double len1 = glm::length(a1), len2 = glm::length(a2);
      if (std::abs(len1 - len2) > 1e-9 * std::max(len1, len2)) {
        warnings.push_back(l.where.str() + ": warning: orient needs axes of equal length; both get their mean");
        const double mean = 0.5 * (len1 + len2);
        if (len1 > 0) a1 *= mean / len1;
        if (len2 > 0) a2 *= mean / len2;
      }
    }
    j["area_size"] = {l.size1, l.size2};
    j["area_axis1"] = vec(mirror(a1));
    j["area_axis2"] = vec(mirror(a2));
    if (l.adaptive != 100) j["adaptive"] = l.adaptive;
    if (l.jitter) j["jitter"] = true;
    if (circular) j["circular"] = true;
    if (l.orient) j["orient"] = true;
    if (l.area_illumination) j["area_illumination"] = true;
  }

  // ---- objects (section 7)

  // A top-level union only groups its parts: each becomes a shape of its own.
  void top_level(const Object& o, const Mat4& parent, const pov::Texture* texture, const Mat4& texture_space,
                 const std::optional<pov::Interior>& interior) {
    const Mat4 world = parent * o.transform;
    const pov::Texture* tex = o.texture ? o.texture.get() : texture;
    // Where the texture sits, seen from this object's own space.
    const Mat4 tex_space = o.texture ? o.texture_to_object : glm::inverse(o.transform) * texture_space;
    const std::optional<pov::Interior> in = o.interior ? o.interior : interior;
    for (const auto& l : o.lights) light(*l, world);
    if (o.type == "union" && !o.inverse) {
      // The union's no_shadow, no_image and no_reflection hold for its parts.
      const bool shadow = no_shadow_, image = no_image_, reflection = no_reflection_;
      no_shadow_ = no_shadow_ || o.no_shadow;
      no_image_ = no_image_ || o.no_image;
      no_reflection_ = no_reflection_ || o.no_reflection;
      for (const auto& c : o.children) top_level(*c, world, tex, tex_space, in);
      no_shadow_ = shadow, no_image_ = image, no_reflection_ = reflection;
      return;
    }
    if (!o.params.size() && o.children.empty()) return;  // an empty CSG
    const std::string pointer = "/shapes/" + std::to_string(shapes_.size());
    Json j = shape(o, world, tex, tex_space, in, pointer, true);
    shapes_.push_back(std::move(j));
  }

  Json shape(const Object& o, const Mat4& transform, const pov::Texture* tex, const Mat4& tex_space,
             const std::optional<pov::Interior>& interior, const std::string& pointer, bool top) {
    locate(pointer, o.where);
    // Where this shape sits in the world, for its material's normal pattern.
    const Mat4 outer = to_world_;
    to_world_ = top ? transform : outer * transform;
    struct Restore {
      Mat4& m;
      Mat4 saved;
      ~Restore() { m = saved; }
    } restore{to_world_, outer};
    try {
      Transform{transform};  // glint's own test of a usable matrix
    } catch (const std::invalid_argument&) {
      throw Unsupported(o.where, "an object scaled to nothing (a singular transform) is not supported yet");
    }
    Json j = {{"type", o.type}};
    const Json& p = o.params;
    if (o.type == "sphere") {
      j["center"] = vec(mirror(vec_of(p["center"])));
      j["radius"] = p["radius"];
    } else if (o.type == "box") {
      const Vec3 a = mirror(vec_of(p["min"])), b = mirror(vec_of(p["max"]));
      const Vec3 lo = glm::min(a, b), hi = glm::max(a, b);
      const int flat = (lo.x == hi.x) + (lo.y == hi.y) + (lo.z == hi.z);
      if (flat == 1) {
        // POV-Ray shows a box of no thickness as its one face: a rectangle.
        const int n = lo.x == hi.x ? 0 : lo.y == hi.y ? 1 : 2, u = (n + 1) % 3, v = (n + 2) % 3;
        Json points = Json::array();
        for (const auto& [du, dv] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
          Vec3 c = lo;
          c[u] = du ? hi[u] : lo[u];
          c[v] = dv ? hi[v] : lo[v];
          for (int k = 0; k < 3; ++k) points.push_back(c[k]);
        }
        j = {{"type", "polygon"}, {"points", points}};
      } else if (flat > 1) {
        throw Unsupported(o.where, "a box flat in two or three axes (a line or a point) is not supported yet");
      } else {
        j["min"] = vec(lo);
        j["max"] = vec(hi);
      }
    } else if (o.type == "cylinder" || o.type == "cone") {
      j["base"] = vec(mirror(vec_of(p["base"])));
      j["cap"] = vec(mirror(vec_of(p["cap"])));
      for (const char* k : {"radius", "base_radius", "cap_radius", "open"})
        if (p.contains(k)) j[k] = p[k];
    } else if (o.type == "plane") {
      j["normal"] = vec(mirror(vec_of(p["normal"])));
      j["offset"] = p["offset"];
    } else if (o.type == "torus") {
      j["major_radius"] = p["major_radius"];
      j["minor_radius"] = p["minor_radius"];
    } else if (o.type == "disc") {
      j["center"] = vec(mirror(vec_of(p["center"])));
      j["normal"] = vec(mirror(vec_of(p["normal"])));
      j["radius"] = p["radius"];
      if (p.contains("inner_radius")) j["inner_radius"] = p["inner_radius"];
    } else if (o.type == "polygon" || o.type == "mesh" || o.type == "bezier_patch") {
      for (auto it = p.begin(); it != p.end(); ++it) {
        const std::string& k = it.key();
        if (k == "positions" || k == "normals" || k == "points" || k == "holes") {
          Json flat = it.value();
          for (size_t i = 2; i < flat.size(); i += 3) flat[i] = -flat[i].get<double>();
          j[k] = flat;
        } else {
          j[k] = it.value();
        }
      }
    } else if (o.type == "text") {
      for (const char* k : {"font", "text", "thickness"}) j[k] = p[k];
      j["offset"] = vec(mirror(vec_of(p["offset"])));  // glint's text is extruded toward -z: the mirror
    } else if (o.type == "blob") {
      // Centres and ends mirrored, each component's frame conjugated by the mirror.
      j["threshold"] = p["threshold"];
      for (const char* list : {"spheres", "cylinders"}) {
        if (!p.contains(list)) continue;
        const size_t stride = std::string(list) == "spheres" ? 5 : 8;
        Json out = p[list];
        for (size_t i = 0; i < out.size(); i += stride) {
          out[i + 2] = -out[i + 2].get<double>();
          if (stride == 8) out[i + 5] = -out[i + 5].get<double>();
        }
        j[list] = out;
      }
      if (p.contains("frames")) {
        Json frames = Json::array();
        for (const Json& f : p["frames"]) {
          Mat4 m;
          for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = f[size_t(4 * c + r)].get<double>();
          frames.push_back(matrix_steps(mirror(m)));
        }
        j["frames"] = frames;
      }
    } else if (o.type == "isosurface") {
      // glint's object point is POV-Ray's mirrored: the expression reads (x, y, -z).
      function_expression(*o.function, {"x", "y", "(-z)"}, o.where, j);
      for (const char* k : {"threshold", "accuracy", "max_gradient", "open", "sphere_radius"})
        if (p.contains(k)) j[k] = p[k];
      if (p.contains("bounds_min")) {
        const Vec3 a = mirror(vec_of(p["bounds_min"])), b = mirror(vec_of(p["bounds_max"]));
        j["bounds_min"] = vec(glm::min(a, b));
        j["bounds_max"] = vec(glm::max(a, b));
      }
      if (p.contains("sphere_center")) j["sphere_center"] = vec(mirror(vec_of(p["sphere_center"])));
    } else if (o.type == "quadric" || o.type == "polynomial") {
      Json k = p["coefficients"];
      if (o.type == "quadric") {
        for (int i : {4, 5, 8}) k[size_t(i)] = -k[size_t(i)].get<double>();  // the terms odd in z
      } else {
        j["degree"] = p["degree"];
        const int degree = p["degree"].get<int>();
        size_t index = 0;  // POV-Ray's order; the terms odd in z change sign
        for (int a = degree; a >= 0; --a)
          for (int b = degree - a; b >= 0; --b)
            for (int c = degree - a - b; c >= 0; --c, ++index)
              if (c % 2) k[index] = -k[index].get<double>();
      }
      j["coefficients"] = k;
      // glint's quadrics are clipped to a box; POV-Ray's unclipped one gets a box far beyond
      // any scene (the roots are solved in double, so its size costs no precision near the camera).
      const Vec3 far(kUnboundedQuadric);
      const Vec3 a = mirror(p.contains("bounds_min") ? vec_of(p["bounds_min"]) : -far);
      const Vec3 b = mirror(p.contains("bounds_max") ? vec_of(p["bounds_max"]) : far);
      j["bounds_min"] = vec(glm::min(a, b));
      j["bounds_max"] = vec(glm::max(a, b));
    } else {  // merge, intersection, difference, clip, and a union inside one of them or inverted
      j["type"] = "csg";
      j["operation"] = o.type;
      if (o.inverse) j["inverse"] = true;
      Json parts = Json::array();
      // glint's CSG hands its operands' textures the point in the outermost composite's frame:
      // their texture spaces are placed there, not in each operand's own frame.
      const bool outermost = !in_composite_;
      if (outermost) composite_to_world_ = to_world_;
      in_composite_ = true;
      struct EndComposite {
        bool& flag;
        bool outermost;
        ~EndComposite() { if (outermost) flag = false; }
      } end_composite{in_composite_, outermost};
      const Mat4 to_composite = glm::inverse(composite_to_world_) * to_world_;
      for (const auto& c : o.children) {
        // POV-Ray gives the flat shapes a plane's inside in CSG; glint's CSG takes closed solids.
        if (c->type == "disc" || c->type == "polygon")
          throw Unsupported(c->where, "a " + c->type + " inside a CSG (POV-Ray takes its plane's inside) is not supported yet");
        if (c->params.contains("open") && c->params["open"] == true)
          throw Unsupported(c->where, "an open " + c->type + " inside a CSG or clipped_by is not supported yet");
        if (c->type == "mesh" || c->type == "text" || c->type == "bezier_patch")
          throw Unsupported(c->where, std::string(o.type == "clip" ? "clipped_by on" : "CSG of") + " a " + c->type +
                                          " (a triangle mesh in glint) is not supported yet");
        const pov::Texture* ct = c->texture ? c->texture.get() : tex;
        const Mat4 cs = c->texture ? to_composite * c->transform * c->texture_to_object : tex_space;
        const std::optional<pov::Interior> ci = c->interior ? c->interior : interior;
        parts.push_back(shape(*c, c->transform, ct, cs, ci, pointer + "/shapes/" + std::to_string(parts.size()), false));
      }
      if (!o.lights.empty() && !top) throw Unsupported(o.where, "a light_source inside a nested CSG is not supported yet");
      j["shapes"] = parts;
    }
    if (o.inverse && j["type"] != "csg") {
      if (interior && interior->ior != 1)
        throw Unsupported(o.where, "inverse on a single clear object is not supported yet");
    }
    const Json steps = matrix_steps(mirror(transform));
    if (!steps.empty()) j["transform"] = steps;
    if (o.no_shadow && !top) throw Unsupported(o.where, "no_shadow on a part of a CSG is not supported yet");
    if (o.no_shadow || no_shadow_) j["shadows"] = false;
    if ((o.no_image || o.no_reflection) && !top)
      throw Unsupported(o.where, std::string(o.no_image ? "no_image" : "no_reflection") + " on a part of a CSG is not supported yet");
    if (o.no_image || (top && no_image_)) j["seen_by_camera"] = false;
    if (o.no_reflection || (top && no_reflection_)) j["seen_in_reflections"] = false;
    // glint's triangle meshes (mesh, bezier_patch, text) give textures the world point, not the
    // object's: their texture space is then placed in the world.
    const bool world_frame = o.type == "mesh" || o.type == "bezier_patch" || o.type == "text";
    texture_frame_to_world_ = world_frame ? Mat4(1.0) : in_composite_ ? composite_to_world_ : to_world_;
    j["material"] = material(tex, world_frame ? to_world_ * tex_space : tex_space, interior, o.where);
    if (o.inverse && j["type"] != "csg" && !top) {
      // An inverted part of a CSG is its complement: glint inverts composites, so it becomes a
      // union of one shape, inverted.
      Json wrapper = {{"type", "csg"}, {"operation", "union"}, {"inverse", true}, {"material", j["material"]}};
      if (j.contains("shadows")) wrapper["shadows"] = j["shadows"];
      wrapper["shapes"] = Json::array({j});
      return wrapper;
    }
    return j;
  }

  // ---- materials (section 3)

  // A glint texture value for a pigment seen from object space through `space`.
  static void check_colour(const Vec3& c, const SourceLocation& where) {
    if (c.x < 0 || c.y < 0 || c.z < 0)
      throw Unsupported(where, "negative colours (light taken away) are not supported yet");
  }

  // What of a pigment's colour (r g b filter transmit) a glint texture carries: the colour C, the
  // light it lets through unbent T = C·filter + transmit, or its opacity 1 − filter − transmit.
  enum class Channel { Colour, Transmit, Opacity };
  static Vec3 channel(const pov::Color5& c, Channel ch) {
    const Vec3 rgb(c[0], c[1], c[2]);
    switch (ch) {
      case Channel::Colour: return rgb;
      case Channel::Transmit: return rgb * c[3] + Vec3(c[4]);
      case Channel::Opacity: return Vec3(1 - c[3] - c[4]);
    }
    return rgb;
  }
  // Whether any colour of the pigment lets light through.
  static bool is_clear(const pov::Pigment* p) {
    if (!p) return false;
    if (p->color[3] != 0 || p->color[4] != 0) return true;
    if (p->pattern == "image_map" &&
        (p->image.once || p->image.alpha || p->image.filter_all != 0 || p->image.transmit_all != 0))
      return true;
    for (const auto& e : p->entries)
      if (is_clear(e.get())) return true;
    for (const auto& [at, e] : p->pigment_map)
      if (is_clear(e.get())) return true;
    if (p->color_map)
      for (const auto& [at, c] : *p->color_map)
        if (c[3] != 0 || c[4] != 0) return true;
    return false;
  }

  Json pigment(const pov::Pigment* p, const Mat4& space, const SourceLocation& where,
               Channel ch = Channel::Colour) {
    if (p) check_colour(Vec3(p->color[0], p->color[1], p->color[2]), p->where.file.empty() ? where : p->where);
    for (const auto& e : p ? p->entries : std::vector<std::shared_ptr<const pov::Pigment>>{})
      check_colour(Vec3(e->color[0], e->color[1], e->color[2]), p->where);
    if (!p || p->pattern.empty()) return rgb(channel(p ? p->color : pov::Color5{0, 0, 0, 0, 0}, ch));
    const Mat4 to_object = space * p->transform;
    if (p->pattern == "average") return average(*p, to_object, ch);
    if (p->pattern == "image_map") return image_map(p->image, to_object, ch);
    if (p->pattern != "checker" && p->pattern != "hexagon") return mapped_pattern(*p, to_object, ch);
    // A block's colours, or its pigments, which the block's transforms move too.
    auto entry = [&](size_t i) {
      const auto& e = p->entries[i];
      return e->pattern.empty() ? rgb(channel(e->color, ch)) : pigment(e.get(), to_object, where, ch);
    };
    if (p->pattern == "hexagon") {
      // The pattern's frame as a transform that glint inverts at its own mirrored object point.
      return {{"type", "hexagon"}, {"color1", entry(0)}, {"color2", entry(1)}, {"color3", entry(2)},
              {"transform", matrix_steps(pov::scaling({1, 1, -1}) * to_object)}};
    }
    Mat4 linear = to_object;
    linear[3] = Vec4(0, 0, 0, 1);
    const double size = uniform_scale(linear);
    if (size == 0) {
      // Turned or stretched: the cells' frame as a transform, which glint inverts at its own,
      // mirrored, object point: T = S to_object gives back POV-Ray's pattern point exactly.
      return {{"type", "checker"}, {"color1", entry(0)}, {"color2", entry(1)},
              {"transform", matrix_steps(pov::scaling({1, 1, -1}) * to_object)}};
    }
    const Vec3 move = Vec3(to_object[3]) / size;
    // POV-Ray counts floor(a), a = (z - move) + 1e-10, where glint sees -z. Shifted by one cell
    // less 2e-10, glint counts floor(1 - a) = -floor(a): the same parity, on the cell walls (z
    // whole) too. x and y just take the move back.
    return {{"type", "checker"}, {"color1", entry(0)}, {"color2", entry(1)}, {"size", size},
            {"offset", Json::array({-move.x, -move.y, move.z + 1 - 2e-10})}};
  }

  // The image itself, with the filter and transmit it lends the pigment.
  Json image_map(const pov::Pigment::ImageMap& m, const Mat4& to_object, Channel ch) {
    static const char* const kMappings[] = {"planar", "spherical", "cylindrical"};
    Json t = {{"type", "image_map"},
              {"file", m.file},
              {"mapping", kMappings[m.map_type]},
              {"interpolate", m.interpolate == 2 ? "bilinear" : m.interpolate == 4 ? "normalized_distance" : "none"},
              {"once", m.once},
              {"filter_all", m.filter_all},
              {"transmit_all", m.transmit_all},
              {"output", ch == Channel::Colour ? "color" : ch == Channel::Transmit ? "transmit" : "opacity"},
              {"transform", matrix_steps(pov::scaling({1, 1, -1}) * to_object)}};
    if (m.gamma > 0) t["gamma"] = m.gamma;
    if (m.srgb) t["decode"] = "srgb";
    // What POV-Ray computes on (see the warnings in write()): values encoded by assumed_gamma G.
    // A scene for POV-Ray < 3.7, or one without #version, takes the file's values as stored unless
    // its image_map says otherwise (measured: its files are read in the scene's own gamma).
    const double working = scene_.assumed_gamma && *scene_.assumed_gamma > 0 ? *scene_.assumed_gamma : 1.0;
    if ((scene_.version < 3.7 || !scene_.version_given) && m.gamma == 0 && !m.srgb) {
      t["decode"] = "linear";
    } else if (std::abs(working - 1) > 1e-9) {
      t["working_gamma"] = working;
    }
    return t;
  }

  // POV-Ray's average: its pigment_map's pigments, each weighted, moved by its transforms too.
  Json average(const pov::Pigment& p, const Mat4& to_object, Channel ch) {
    if (p.pigment_map.empty()) throw Unsupported(p.where, "average without a pigment_map is not supported yet");
    Json textures = Json::array(), weights = Json::array();
    for (const auto& [weight, e] : p.pigment_map) {
      textures.push_back(pigment(e.get(), to_object, p.where, ch));
      weights.push_back(weight);
    }
    return {{"type", "average"}, {"textures", textures}, {"weights", weights}};
  }

  // A POV-Ray function's body as an expression over `vars` (POV-Ray's x, y, z in glint's terms)
  // into j's "expression", and the pigments it reads into "inputs", each once. They are read at
  // POV-Ray's point, so they are written in that space (mirrored back: their own transform is
  // all that moves them).
  void function_expression(const pov::FnNode& body, const std::vector<std::string>& vars, const SourceLocation& where,
                           Json& j) {
    Json inputs = Json::array();
    std::map<const pov::Pigment*, int> index;
    j["expression"] = pov::function_text(body, vars, [&](const pov::FnNode& n) {
      const auto [it, added] = index.emplace(n.pigment.get(), int(inputs.size()));
      if (added) inputs.push_back(pigment(n.pigment.get(), pov::scaling({1, 1, -1}), where));
      return it->second;
    });
    if (!inputs.empty()) j["inputs"] = inputs;
  }

  // A colour map cut to [0, 1], where pattern values lie (POV-Ray scenes have stops beyond):
  // the colour at each end is interpolated from the stops around it.
  static pov::ColorMap clipped(const pov::ColorMap& m) {
    auto at = [&](double v) {
      if (v <= m.front().first) return m.front().second;
      for (size_t i = 1; i < m.size(); ++i)
        if (v <= m[i].first) {
          const double w = (v - m[i - 1].first) / (m[i].first - m[i - 1].first);
          pov::Color5 c;
          for (int k = 0; k < 5; ++k) c[k] = m[i - 1].second[k] + w * (m[i].second[k] - m[i - 1].second[k]);
          return c;
        }
      return m.back().second;
    };
    pov::ColorMap out;
    if (m.front().first < 0) out.push_back({0.0, at(0)});
    for (const auto& e : m)
      if (e.first >= 0 && e.first <= 1) out.push_back(e);
    if (m.back().first > 1) out.push_back({1.0, at(1)});
    if (out.empty()) out = {{0.0, at(0)}, {1.0, at(1)}};
    return out;
  }

  // The colour map a pattern has when the scene gives none: grey from black to white, or the
  // pattern's own built-in one, which POV-Ray's documentation only names (wood "light and dark
  // brown", radial "yellow, magenta and cyan"): these stops are measured from POV-Ray renders
  // (docs/povray_model.md, section 5).
  static const pov::ColorMap& default_color_map(const std::string& pattern) {
    using M = pov::ColorMap;
    static const M grey{{0.0, {0, 0, 0, 0, 0}}, {1.0, {1, 1, 1, 0, 0}}};
    static const M radial{{0.0, {1, 0.5, 0.5, 0, 0}},     {1 / 6.0, {1, 1, 0, 0, 0}}, {0.5, {0, 1, 1, 0, 0}},
                          {5 / 6.0, {1, 0, 1, 0, 0}}, {1.0, {1, 0.5, 0.5, 0, 0}}};
    static const M marble{{0.0, {0.9, 0.8, 0.8, 0, 0}}, {0.9, {0.9, 0.08, 0.08, 0, 0}}, {0.9, {0, 0, 0, 0, 0}},
                          {1.0, {0, 0, 0, 0, 0}}};
    static const M wood{{0.0, {0.666, 0.312, 0.2, 0, 0}}, {0.6, {0.666, 0.312, 0.2, 0, 0}},
                        {0.6, {0.4, 0.133, 0.066, 0, 0}}, {1.0, {0.4, 0.133, 0.066, 0, 0}}};
    static const M bozo{{0.0, {1, 1, 1, 0, 0}}, {0.4, {1, 1, 1, 0, 0}}, {0.4, {0, 1, 0, 0, 0}}, {0.6, {0, 1, 0, 0, 0}},
                        {0.6, {0, 0, 1, 0, 0}}, {0.8, {0, 0, 1, 0, 0}}, {0.8, {1, 0, 0, 0, 0}}, {1.0, {1, 0, 0, 0, 0}}};
    // mandel alone of the fractal patterns (julia and magnet render grey).
    static const M mandel{{0.0, {0, 0, 0, 0, 0}},     {0.001, {0, 0, 0, 0, 0}}, {0.001, {0, 1, 1, 0, 0}},
                          {0.012, {1, 1, 0, 0, 0}}, {0.015, {1, 0, 1, 0, 0}}, {0.1, {0, 1, 1, 0, 0}},
                          {1.0, {0, 1, 1, 0, 0}}};
    static const M agate{{0.0, {1, 1, 1, 0, 0}},         {0.5, {0.95, 0.75, 0.5, 0, 0}}, {0.5, {0.9, 0.7, 0.5, 0, 0}},
                         {0.6, {0.9, 0.7, 0.4, 0, 0}}, {0.6, {1, 0.7, 0.4, 0, 0}},      {1.0, {0.6, 0.3, 0, 0, 0}}};
    if (pattern == "bozo") return bozo;
    if (pattern == "radial") return radial;
    if (pattern == "marble") return marble;
    if (pattern == "wood") return wood;
    if (pattern == "agate") return agate;
    if (pattern == "mandel") return mandel;
    return grey;
  }

  // gradient, wood, marble, granite, wrinkles and bozo are glint's gradient, wood, marble, granite,
  // wrinkles and noise, defined as POV-Ray defines them (wrinkles by its measured distribution; its noise is glint's own: the noise patterns match in
  // distribution, not point by point; gradient without turbulence matches exactly). glint
  // evaluates them at T^-1 of its object point, which is POV-Ray's mirrored: T = S to_object.
  Json mapped_pattern(const pov::Pigment& p, const Mat4& to_object, Channel ch) {
    const bool turbulent = p.wave.turbulence != Vec3(0) || p.pattern == "wood" || p.pattern == "marble" ||
                           p.pattern == "gradient" || p.pattern == "agate";
    Json map = Json::array();
    // The map interpolates C·filter + transmit between stops linearly, where POV-Ray interpolates
    // C and filter and multiplies: the same at the stops and wherever filter or C is constant.
    if (!p.pigment_map.empty()) {
      // Its pigments blend between stops as a colour map's colours do, moved by this pigment's
      // transforms as well as their own.
      for (const auto& [at, e] : p.pigment_map) {
        if (at < 0 || at > 1) throw Unsupported(e->where, "pigment_map values outside [0, 1] are not supported yet");
        map.push_back(Json::array({at, pigment(e.get(), to_object, p.where, ch)}));
      }
    } else {
      for (const auto& [at, c] : clipped(p.color_map ? *p.color_map : default_color_map(p.pattern))) {
        check_colour(Vec3(c[0], c[1], c[2]), p.where);
        map.push_back(Json::array({at, rgb(channel(c, ch))}));
      }
    }
    Json t = {{"type", p.pattern == "bozo" || p.pattern == "spotted" ? "noise" : p.pattern}, {"color_map", map},
              {"frequency", p.wave.frequency}, {"phase", p.wave.phase},
              {"transform", matrix_steps(pov::scaling({1, 1, -1}) * to_object)}};
    if (!p.wave.wave.empty()) t["wave"] = p.wave.wave;
    if (p.pattern == "gradient") t["direction"] = Json::array({p.gradient.x, p.gradient.y, p.gradient.z});
    if (p.pattern == "crackle") {
      t["form"] = vec(p.form);
      t["metric"] = p.metric;
      t["offset"] = p.offset;
      t["solid"] = p.solid;
    }
    if (p.pattern == "agate") t["agate_turb"] = p.agate_turb;
    if (p.pattern == "spiral1") t["arms"] = p.arms;
    if (p.pattern == "ripples" || p.pattern == "waves") {
      // POV-Ray applies frequency and phase inside the pattern, and to a pigment's value again.
      t["waves"] = scene_.number_of_waves;
      t["ring_frequency"] = p.wave.frequency;
      t["ring_phase"] = p.wave.phase;
    }
    if (p.pattern == "mandel" || p.pattern == "julia" || p.pattern == "magnet") fractal(p.fractal, t);
    if (p.pattern == "function") function_expression(*p.function, {"x", "y", "z"}, p.where, t);
    if (turbulent) {
      // A turbulence that differs by axis: its largest component, and each axis's share of it.
      const Vec3 turb = glm::abs(p.wave.turbulence);
      const double most = std::max({turb.x, turb.y, turb.z});
      t["turbulence"] = most;
      if (most > 0 && (turb.x != turb.y || turb.y != turb.z)) t["turbulence_axes"] = vec(turb / most);
      t["octaves"] = p.wave.octaves;
      t["omega"] = p.wave.omega;
      t["lambda"] = p.wave.lambda;
    }
    return t;
  }

  static void fractal(const pov::Pigment::Fractal& f, Json& t) {
    t["type"] = "fractal";
    t["set"] = f.julia ? "julia" : "mandel";
    t["formula"] = f.formula == 0 ? "power" : f.formula == 1 ? "magnet1" : "magnet2";
    if (f.julia) t["c"] = Json::array({f.c_re, f.c_im});
    if (f.formula == 0) t["exponent"] = f.exponent;
    t["iterations"] = f.iterations;
    t["interior"] = f.interior;
    t["interior_factor"] = f.interior_factor;
    t["exterior"] = f.exterior;
    t["exterior_factor"] = f.exterior_factor;
  }

  // A normal pattern as glint's bump (docs/povray_model.md section 6): the pattern's value as a
  // height, differenced in 3D in the pattern's own frame over POV-Ray's accuracy and tilting the
  // normal there by 2/15 of the amount per unit of gradient, as POV-Ray does. bumps is a noise
  // vector, not a slope: a noise height on glint's Blinn bump stands in for it, with strength
  // kBumpsSlope times the amount and the pattern's scale in the world, so its slopes spread alike.
  struct Bump {
    Json height;
    double strength, step;
    Json frame;  // null for Blinn's bump
  };
  std::optional<Bump> normal_bump(const pov::Normal& n, const Mat4& space) {
    const double scale =
        std::cbrt(std::abs(glm::determinant(Mat3(texture_frame_to_world_ * space * n.pattern.transform))));
    if (!(scale > 0) || !std::isfinite(scale))
      throw Unsupported(n.where, "a normal pattern scaled to nothing is not supported yet");
    pov::Pigment values = n.pattern;
    if (values.pattern == "checker" || values.pattern == "hexagon") {
      auto level = [](double v) {
        auto e = std::make_shared<pov::Pigment>();
        e->color = {v, v, v, 0, 0};
        return e;
      };
      // The blocks' heights: 0 and 1 for checker; 0, 1/2 and 1 for hexagon (fitted to a POV-Ray render).
      values.entries = {level(0), level(values.pattern == "hexagon" ? 0.5 : 1)};
      if (values.pattern == "hexagon") values.entries.push_back(level(1));
    } else {
      if (values.pattern == "bumps") values.pattern = "bozo";
      values.color_map = std::make_shared<pov::ColorMap>(
          pov::ColorMap{{0.0, pov::Color5{0, 0, 0, 0, 0}}, {1.0, pov::Color5{1, 1, 1, 0, 0}}});
    }
    Json height = pigment(&values, space, n.where);
    if (values.pattern == "ripples" || values.pattern == "waves") {
      // Their normals take frequency and phase inside the pattern only (POV-Ray allows them no wave).
      height["frequency"] = 0.0;
      height["phase"] = 0.0;
    }
    if (n.pattern.pattern == "bumps")  // POV-Ray's four samples lie accuracy away, accuracy/sqrt(3) along an axis
      return Bump{height, kBumpsSlope * n.amount * scale, n.accuracy / std::sqrt(3.0) * scale, Json()};
    return Bump{height, 2.0 / 15.0 * n.amount, n.accuracy,
                matrix_steps(pov::scaling({1, 1, -1}) * space * n.pattern.transform)};
  }

  // The glint material of a texture, named once for every shape that has the same one.
  std::string material(const pov::Texture* t, const Mat4& space, std::optional<pov::Interior> interior,
                       const SourceLocation& where) {
    const Json m = material_json(t, space, interior, where);
    const SourceLocation at = t && !t->where.file.empty() ? t->where : where;
    const std::string key = m.dump();
    auto it = material_names_.find(key);
    if (it != material_names_.end()) return it->second;
    const std::string name = "m" + std::to_string(material_names_.size());
    material_names_[key] = name;
    materials_[name] = m;
    locate("/materials/" + name, at);
    return name;
  }

  // One layer's material; a layered texture's chain of phong layers (each `under` the next, the
  // one normal pattern they may have on the top); a checker of two textures as a mix by the
  // checker's 0 or 1.
  Json material_json(const pov::Texture* t, const Mat4& space, const std::optional<pov::Interior>& interior,
                     const SourceLocation& where) {
    if (t && !t->pattern.empty()) {
      Json parts[2];
      for (int i = 0; i < 2; ++i) {
        parts[i] = material_json(t->entries[size_t(i)].get(), space * t->transform, interior, where);
        if (parts[i].contains("bump"))
          throw Unsupported(t->where, "a normal pattern inside a texture pattern is not supported yet");
      }
      pov::Pigment cells;
      cells.pattern = "checker";
      cells.where = t->where;
      for (const double v : {0.0, 1.0}) {
        auto e = std::make_shared<pov::Pigment>();
        e->color = {v, v, v, 0, 0};
        cells.entries.push_back(e);
      }
      return {{"type", "mix"}, {"a", parts[0]}, {"b", parts[1]}, {"amount", pigment(&cells, space * t->transform, where)}};
    }
    if (!t || t->layers.empty()) return layer_material(t ? *t : pov::Texture{}, space, interior, where);
    Json m, bump;
    for (const auto& layer : t->layers) {
      Json j = material_json(layer.get(), space * t->transform, interior, where);
      if (j.contains("bump")) {
        if (!bump.is_null()) throw Unsupported(layer->where, "several layers with normal patterns are not supported yet");
        for (const char* k : {"bump", "bump_strength", "bump_step", "bump_frame"})
          if (j.contains(k)) bump[k] = j[k], j.erase(k);
      }
      if (j["type"] != "phong")
        throw Unsupported(layer->where, "a glass, mirror or patterned layer in a layered texture is not supported yet");
      // An opaque layer hides the ones below it.
      if (!m.is_null() && j.contains("transmit")) j["under"] = m;
      m = j;
    }
    for (auto it = bump.begin(); it != bump.end(); ++it) m[it.key()] = it.value();
    return m;
  }

  Json layer_material(const pov::Texture& tex, const Mat4& space, std::optional<pov::Interior> interior,
                      const SourceLocation& where) {
    pov::Finish f = tex.finish;
    const SourceLocation at = !tex.where.file.empty() ? tex.where : where;
    if (f.where.file.empty()) f.where = at;  // the default finish: blame the object
    const std::optional<Bump> bump = tex.normal ? normal_bump(*tex.normal, space * tex.transform) : std::nullopt;
    if (f.emission != Vec3(0)) throw Unsupported(f.where, "finish emission is not supported yet");
    if (f.reflection_exponent != 1) throw Unsupported(f.where, "reflection exponent is not supported yet");
    if (!f.fresnel && f.reflection_min != f.reflection_max)
      throw Unsupported(f.where, "variable reflection (reflection { min, max }) is not supported yet");
    check_colour(f.ambient, f.where);
    check_colour(f.reflection_min, f.where);
    check_colour(f.reflection_max, f.where);
    if (f.ior > 0 && !interior) {  // the pre-3.5 place of ior
      interior = pov::Interior{};
      interior->ior = f.ior;
    }
    const pov::Pigment* pg = tex.pigment.get();
    const pov::Color5 c = pg && pg->pattern.empty() ? pg->color : pov::Color5{0, 0, 0, 0, 0};
    const Mat4 pattern_space = space * tex.transform;
    const bool clear = is_clear(pg);
    const bool bends = interior && interior->ior != 1;
    Json m;
    if (!clear && f.fresnel) {
      if (f.diffuse != 0 || f.ambient != Vec3(0) || f.phong != 0 || f.specular != 0 || f.reflection_min != Vec3(0))
        throw Unsupported(f.where, "fresnel reflection on a surface that is not a pure mirror is not supported yet");
      m = {{"type", "mirror"}, {"tint", rgb(f.reflection_max)}, {"fresnel", true},
           {"ior", interior ? interior->ior : 1.0}};
    } else if (bends && pg && pg->pattern.empty() && std::abs(1 - c[3] - c[4]) <= 1e-9 && f.phong == 0 &&
               f.specular == 0 && f.fresnel && f.reflection_min == Vec3(0) && f.reflection_max == Vec3(1) &&
               f.conserve_energy) {
      // POV-Ray's glass: all clear, Fresnel reflection, energy conserved.
      const Vec3 tint = Vec3(c[0], c[1], c[2]) * c[3] + Vec3(c[4]);
      m = {{"type", "glass"}, {"ior", interior->ior}, {"tint", rgb(tint)}};
    } else {
      // Opaque, or clear: light passes a clear part, bent by the interior's ior (section 3). With
      // no change of index Fresnel's reflectance is 0, so reflection { min, max fresnel } is min.
      if (bends && f.fresnel)
        throw Unsupported(f.where, "fresnel reflection on a refracting surface other than glass is not supported yet");
      const Vec3 reflection = f.fresnel ? f.reflection_min : f.reflection_max;
      if (f.conserve_energy && clear && reflection != Vec3(0))
        throw Unsupported(f.where, "conserve_energy on a clear reflecting surface other than glass is not supported yet");
      m = {{"type", "phong"},
           {"color", pigment(pg, pattern_space, at)},
           {"ambient", rgb(f.ambient)},
           {"diffuse", f.diffuse},
           {"brilliance", f.brilliance},
           {"phong", f.phong},
           {"phong_size", f.phong_size},
           {"specular", f.specular},
           {"roughness", f.roughness},
           {"reflection", rgb(reflection)}};
      if (f.metallic != 0) m["metallic"] = f.metallic;
      if (f.reflection_metallic != 0) m["reflection_metallic"] = f.reflection_metallic;
      if (f.crand != 0) m["crand"] = f.crand;
      if (clear) {
        m["transmit"] = pigment(pg, pattern_space, at, Channel::Transmit);
        m["opacity"] = pigment(pg, pattern_space, at, Channel::Opacity);
      }
      if (clear && bends) {
        if (interior->fade_distance != 0)
          throw Unsupported(interior->where, "interior fade on a refracting surface other than glass is not supported yet");
        m["ior"] = interior->ior;
      }
    }
    if ((f.metallic != 0 || f.reflection_metallic != 0) && m["type"] != "phong")
      throw Unsupported(f.where, "metallic on a fresnel mirror or a glass is not supported yet");
    if (f.crand != 0 && m["type"] != "phong")
      throw Unsupported(f.where, "crand on a fresnel mirror or a glass is not supported yet");
    if (interior && interior->fade_distance != 0 && m["type"] == "glass") {
      if (interior->fade_power < 1000)
        throw Unsupported(interior->where, "interior fade_power below 1000 is not supported yet (glint's "
                                           "absorption is exponential)");
      m["absorption"] = rgb((Vec3(1) - interior->fade_color) / interior->fade_distance);
    }
    if (bump) {
      m["bump"] = bump->height;
      m["bump_strength"] = bump->strength;
      m["bump_step"] = bump->step;
      if (!bump->frame.is_null()) m["bump_frame"] = bump->frame;
    }
    return m;
  }

  const pov::ParsedScene& scene_;
  int width_, height_;
  bool lenient_;
  Mat4 to_world_{1.0};  // the shape being written, object space to the world
  Mat4 texture_frame_to_world_{1.0};  // the frame its textures are evaluated in, to the world
  bool in_composite_ = false;           // writing the operands of a CSG
  Mat4 composite_to_world_{1.0};        // the outermost CSG's frame, where its operands' textures are read
  Json lights_, shapes_, materials_;
  std::map<std::string, std::string> material_names_;
  bool no_shadow_ = false;      // inside a top-level union marked no_shadow
  bool no_image_ = false;       // ... no_image
  bool no_reflection_ = false;  // ... no_reflection
};

PovScene finish(pov::ParsedScene parsed, const std::string& name, const fs::path& dir,
                const pov::Options& options) {
  Writer w(parsed, options.image_width, options.image_height, options.lenient);
  Json root = w.write();
  PovScene out;
  out.document = Document::from_json(std::move(root), name, dir);
  for (const auto& [pointer, where] : w.locations) {
    const Json& node = out.document->root().at(Json::json_pointer(pointer));
    out.document->locate(node, where);
  }
  out.warnings = std::move(parsed.messages);
  out.warnings.insert(out.warnings.end(), w.warnings.begin(), w.warnings.end());
  out.inputs = std::move(parsed.inputs);
  return out;
}

pov::Options parser_options(const PovImportOptions& options) {
  pov::Options o;
  o.include_dirs = options.include_dirs;
  const auto standard = standard_pov_include_dirs();
  o.include_dirs.insert(o.include_dirs.end(), standard.begin(), standard.end());
  o.lenient = options.lenient;
  o.clock = options.clock;
  o.max_steps = options.max_steps;
  return o;
}

}  // namespace

PovScene translate_pov_scene(const fs::path& path, const PovImportOptions& options) {
  const pov::Options o = parser_options(options);
  pov::ParsedScene parsed = pov::Parser(o).parse_file(path);
  return finish(std::move(parsed), path.string(), path.parent_path(), o);
}

PovScene translate_pov_text(const std::string& text, const std::string& name, const fs::path& dir,
                            const PovImportOptions& options) {
  const pov::Options o = parser_options(options);
  pov::ParsedScene parsed = pov::Parser(o).parse_text(text, name, dir);
  return finish(std::move(parsed), name, dir, o);
}

}  // namespace glint
