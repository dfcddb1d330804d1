// A pinhole camera: every ray leaves the eye point.
#include "camera_frame.h"

#include "glint/contract/plugin.h"

namespace glint {
namespace {

class PinholeCamera final : public Camera {
 public:
  explicit PinholeCamera(const Params& p) : frame_(p) {}

  Ray generate_ray(const CameraSample& s) const override {
    Ray ray;
    ray.origin = frame_.position;
    ray.direction = glm::normalize(frame_.direction(s.film));
    ray.time = s.time;
    ray.has_differentials = true;
    ray.rx_origin = ray.ry_origin = ray.origin;
    const Vec3 d = frame_.direction(s.film);
    ray.rx_direction = glm::normalize(d + frame_.pixel_dx);
    ray.ry_direction = glm::normalize(d + frame_.pixel_dy);
    return ray;
  }
  Vec3 position() const override { return frame_.position; }
  double pixel_footprint(const Vec3& p) const override { return frame_.pixel_footprint(p); }

 private:
  CameraFrame frame_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Camera>(Schema{"camera", "pinhole", "A pinhole camera; the image plane has the film's shape unless aspect says otherwise.",
                              CameraFrame::params()},
                       [](const Params& p) { return std::make_unique<PinholeCamera>(p); });
}
