// A thin-lens camera: rays leave a disc-shaped lens and meet on the plane of focus, giving depth
// of field (Potmesil and Chakravarty 1981; pbrt-v4 section 5.2.3).
#include "camera_frame.h"

#include "glint/contract/plugin.h"
#include "glint/math/sampling.h"

namespace glint {
namespace {

class ThinLensCamera final : public Camera {
 public:
  explicit ThinLensCamera(const Params& p)
      : frame_(p),
        aperture_radius_(p.get_float("aperture_radius")),
        focus_distance_(p.has("focus_distance") ? p.get_float("focus_distance")
                                                : glm::dot(p.get_vec3("look_at") - frame_.position, frame_.axis)) {
    lens_u_ = glm::normalize(frame_.right);
    lens_v_ = glm::normalize(frame_.up);
  }

  Ray generate_ray(const CameraSample& s) const override {
    // The pinhole ray meets the plane of focus (parallel to the image plane) at `focus`.
    const double to_focus = focus_distance_ / frame_.plane_distance;
    const Vec3 d = frame_.direction(s.film);
    const Vec3 focus = frame_.position + to_focus * d;
    const Vec2 disk = aperture_radius_ * sample_uniform_disk(s.lens);
    Ray ray;
    ray.origin = frame_.position + disk.x * lens_u_ + disk.y * lens_v_;
    ray.direction = glm::normalize(focus - ray.origin);
    ray.time = s.time;
    ray.has_differentials = true;
    ray.rx_origin = ray.ry_origin = ray.origin;
    ray.rx_direction = glm::normalize(focus + to_focus * frame_.pixel_dx - ray.origin);
    ray.ry_direction = glm::normalize(focus + to_focus * frame_.pixel_dy - ray.origin);
    return ray;
  }
  bool has_lens() const override { return aperture_radius_ > 0; }
  Vec3 position() const override { return frame_.position; }
  double pixel_footprint(const Vec3& p) const override { return frame_.pixel_footprint(p); }

 private:
  CameraFrame frame_;
  double aperture_radius_, focus_distance_;
  Vec3 lens_u_, lens_v_;
};

std::vector<ParamSpec> thin_lens_params() {
  auto params = CameraFrame::params();
  params.push_back({"aperture_radius", ParamType::Float, 0.05, "Lens radius in scene units", Range::non_negative()});
  params.push_back({"focus_distance", ParamType::Float, Default::none(),
                    "Distance to the plane in focus, along the image plane's normal (default: to look_at)", Range::positive()});
  return params;
}

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Camera>(Schema{"camera", "thin_lens", "A thin-lens camera with depth of field.", thin_lens_params()},
                       [](const Params& p) { return std::make_unique<ThinLensCamera>(p); });
}
