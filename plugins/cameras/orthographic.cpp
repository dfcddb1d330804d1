// An orthographic camera: parallel rays, each leaving its own point of the plane through the eye.
// The view is the area a pinhole camera with the same parameters sees on the plane through
// look_at, or the image plane given by image_right and image_up.
#include "camera_frame.h"

#include "glint/contract/plugin.h"

namespace glint {
namespace {

class OrthographicCamera final : public Camera {
 public:
  explicit OrthographicCamera(const Params& p) : frame_(p) {
    const double scale = frame_.explicit_plane ? 1.0 : frame_.look_distance;
    right_ = frame_.right * scale;
    up_ = frame_.up * scale;
    direction_ = glm::normalize(frame_.forward);
    pixel_height_ = glm::length(up_) / double(p.context()->film().height);
  }

  Ray generate_ray(const CameraSample& s) const override {
    Ray ray;
    ray.origin = origin(s.film);
    ray.direction = direction_;
    ray.time = s.time;
    ray.has_differentials = true;
    ray.rx_origin = ray.origin + frame_.pixel_dx * (glm::length(right_) / glm::length(frame_.right));
    ray.ry_origin = ray.origin + frame_.pixel_dy * (glm::length(up_) / glm::length(frame_.up));
    ray.rx_direction = ray.ry_direction = direction_;
    return ray;
  }
  Vec3 position() const override { return frame_.position; }
  double pixel_footprint(const Vec3&) const override { return pixel_height_; }

 private:
  Vec3 origin(const Vec2& film) const { return frame_.position + (film.x - 0.5) * right_ + (0.5 - film.y) * up_; }

  CameraFrame frame_;
  Vec3 right_, up_, direction_;
  double pixel_height_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Camera>(Schema{"camera", "orthographic",
                              "An orthographic camera: parallel rays along look_at - position over the view "
                              "a pinhole camera sees on the plane through look_at (or image_right by image_up).",
                              CameraFrame::params()},
                       [](const Params& p) { return std::make_unique<OrthographicCamera>(p); });
}
