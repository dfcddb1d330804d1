// The view frame glint's cameras share. Either a right-handed look-at frame whose image plane at
// distance 1 spans the vertical field of view (or, for the wide-angle cameras, a height of 1) and
// the film's aspect ratio, or, with image_right
// and image_up, an image plane given outright: centred on look_at and spanned by those two
// vectors, which may be oblique or mirrored (POV-Ray's direction, right and up).
#pragma once

#include "glint/contract/build_context.h"
#include "glint/contract/camera.h"
#include "glint/contract/params.h"
#include "glint/render/film.h"

namespace glint {

struct CameraFrame {
  Vec3 position;
  Vec3 forward;          // the image plane's centre, from position
  Vec3 right, up;        // the image plane's full width and height
  Vec3 axis;             // unit normal of the image plane, on forward's side
  double plane_distance;  // from position to the image plane along axis (1 for a field of view)
  double look_distance;   // |look_at - position|
  bool explicit_plane;    // image_right and image_up given
  Vec3 pixel_dx, pixel_dy;  // one pixel step on the image plane, for ray differentials

  // with_fov false: the plane is 1 high (what the wide-angle cameras measure their image in).
  static std::vector<ParamSpec> params(bool with_fov = true) {
    std::vector<ParamSpec> list = {
        {"position", ParamType::Vec3, Default::vec(0, 0, 5), "Eye position"},
        {"look_at", ParamType::Vec3, Default::vec(0, 0, 0), "Point the camera looks at"},
        {"up", ParamType::Vec3, Default::vec(0, 1, 0), "Up direction (need not be orthogonal)"},
        {"aspect", ParamType::Float, Default::none(),
         "Width over height of the image plane; default the film's (a POV-Ray camera brings its own, and "
         "then a film of another shape stretches the image)",
         Range::positive()},
        {"image_right", ParamType::Vec3, Default::none(),
         "With image_up: the image plane's width as a vector, the plane centred on look_at (then up, fov "
         "and aspect are not used); it may be oblique to look_at or mirrored"},
        {"image_up", ParamType::Vec3, Default::none(), "With image_right: the image plane's height as a vector"},
    };
    if (with_fov)
      list.insert(list.begin() + 3, {"fov", ParamType::Float, 45.0, "Vertical field of view in degrees", {0, 180, true, true}});
    return list;
  }

  explicit CameraFrame(const Params& p, bool with_fov = true) {
    position = p.get_vec3("position");
    const Vec3 target = p.get_vec3("look_at");
    look_distance = glm::length(target - position);
    if (look_distance == 0) p.fail("look_at", "is the camera position");
    const FilmSettings& film = p.context()->film();
    explicit_plane = p.has("image_right") || p.has("image_up");
    if (explicit_plane) {
      if (!p.has("image_right")) p.fail("image_up", "needs image_right too");
      if (!p.has("image_up")) p.fail("image_right", "needs image_up too");
      forward = target - position;
      right = p.get_vec3("image_right");
      up = p.get_vec3("image_up");
      axis = glm::cross(right, up);
      if (glm::length(axis) < 1e-12 * glm::length(right) * glm::length(up))
        p.fail("image_up", "is parallel to image_right (or one of them is zero)");
      axis = glm::normalize(axis);
      if (glm::dot(axis, forward) < 0) axis = -axis;
      plane_distance = glm::dot(axis, forward);
      if (plane_distance < 1e-9 * look_distance) p.fail("look_at", "lies in the image plane's own directions");
    } else {
      forward = (target - position) / look_distance;
      const Vec3 side = glm::cross(forward, p.get_vec3("up"));
      if (glm::length(side) < 1e-9) p.fail("up", "is parallel to the viewing direction");
      const double height = with_fov ? 2.0 * std::tan(radians(p.get_float("fov")) / 2) : 1.0;
      const double aspect = p.has("aspect") ? p.get_float("aspect") : film.aspect();
      right = glm::normalize(side) * height * aspect;
      up = glm::normalize(glm::cross(side, forward)) * height;
      axis = forward;
      plane_distance = 1;
    }
    pixel_dx = right / double(film.width);
    pixel_dy = -up / double(film.height);
  }

  // One pixel's height on the plane through p parallel to the image plane, seen from position.
  double pixel_footprint(const Vec3& p) const {
    return std::abs(glm::dot(p - position, axis)) / plane_distance * glm::length(pixel_dy);
  }

  // Direction through a film position ((0,0) top left, (1,1) bottom right); not unit length, its
  // component along axis is plane_distance.
  Vec3 direction(const Vec2& film) const { return forward + (film.x - 0.5) * right + (0.5 - film.y) * up; }
};

}  // namespace glint
