// The view frame both glint cameras share: a right-handed look-at frame whose image plane at
// distance 1 spans the vertical field of view and the film's aspect ratio.
#pragma once

#include "glint/contract/build_context.h"
#include "glint/contract/camera.h"
#include "glint/contract/params.h"
#include "glint/render/film.h"

namespace glint {

struct CameraFrame {
  Vec3 position, forward, right, up;  // right and up span the image plane at distance 1
  Vec3 pixel_dx, pixel_dy;            // one pixel step on that plane, for ray differentials

  static std::vector<ParamSpec> params() {
    return {
        {"position", ParamType::Vec3, Default::vec(0, 0, 5), "Eye position"},
        {"look_at", ParamType::Vec3, Default::vec(0, 0, 0), "Point the camera looks at"},
        {"up", ParamType::Vec3, Default::vec(0, 1, 0), "Up direction (need not be orthogonal)"},
        {"fov", ParamType::Float, 45.0, "Vertical field of view in degrees", {0, 180, true, true}},
        {"aspect", ParamType::Float, Default::none(),
         "Width over height of the image plane; default the film's (a POV-Ray camera brings its own, and "
         "then a film of another shape stretches the image)",
         Range::positive()},
    };
  }

  explicit CameraFrame(const Params& p) {
    position = p.get_vec3("position");
    const Vec3 target = p.get_vec3("look_at");
    if (glm::length(target - position) == 0) p.fail("look_at", "is the camera position");
    forward = glm::normalize(target - position);
    const Vec3 side = glm::cross(forward, p.get_vec3("up"));
    if (glm::length(side) < 1e-9) p.fail("up", "is parallel to the viewing direction");
    const double height = 2.0 * std::tan(radians(p.get_float("fov")) / 2);
    const FilmSettings& film = p.context()->film();
    const double aspect = p.has("aspect") ? p.get_float("aspect") : film.aspect();
    right = glm::normalize(side) * height * aspect;
    up = glm::normalize(glm::cross(side, forward)) * height;
    pixel_dx = right / double(film.width);
    pixel_dy = -up / double(film.height);
  }

  // One pixel's height on the plane through p facing the camera.
  double pixel_footprint(const Vec3& p) const {
    return std::abs(glm::dot(p - position, forward)) * glm::length(pixel_dy);
  }

  // Direction through a film position ((0,0) top left, (1,1) bottom right); not unit length.
  Vec3 direction(const Vec2& film) const { return forward + (film.x - 0.5) * right + (0.5 - film.y) * up; }
};

}  // namespace glint
