// Wide-angle projections that no image plane can hold: fisheye, ultra-wide angle, panoramic,
// cylindrical and spherical. Each maps a film position to a direction in the camera's frame
// (right R, up U, forward D); the mappings are POV-Ray's, measured on its renders
// (docs/povray_model.md section 1), so that its scenes keep their look. The image is measured on
// a plane one unit high unless image_right and image_up give it outright.
#include "camera_frame.h"

#include "glint/contract/plugin.h"

namespace glint {
namespace {

enum class Projection { Fisheye, UltraWide, Panoramic, Cylinder, Spherical };

class WideAngleCamera final : public Camera {
 public:
  WideAngleCamera(const Params& p, Projection projection) : frame_(p, false), projection_(projection) {
    r_ = glm::normalize(frame_.right);
    u_ = glm::normalize(frame_.up);
    d_ = glm::normalize(frame_.forward);
    width_ = glm::length(frame_.right);
    height_ = glm::length(frame_.up);
    const FilmSettings& film = p.context()->film();
    double per_pixel = kPi / film.width;  // radians one pixel spans, for pixel_footprint
    if (projection != Projection::Panoramic) {
      angle_ = radians(p.get_float("angle"));
      per_pixel = angle_ / film.width;
    }
    if (projection == Projection::Fisheye) per_pixel = angle_ * height_ / film.height;
    if (projection == Projection::Spherical) {
      vertical_angle_ = p.has("vertical_angle") ? radians(p.get_float("vertical_angle")) : angle_ / 2;
    }
    if (projection == Projection::Cylinder) {
      vertical_ = p.get_string("axis") == "vertical";
      moving_eye_ = p.get_string("eye") == "moving";
      if (!vertical_) per_pixel = angle_ / film.height;
    }
    radians_per_pixel_ = per_pixel;
    pixel_dx_ = Vec2(1.0 / film.width, 0.0);
    pixel_dy_ = Vec2(0.0, 1.0 / film.height);
  }

  Ray generate_ray(const CameraSample& s) const override {
    Ray ray;
    map(s.film, ray.origin, ray.direction);
    ray.time = s.time;
    ray.has_differentials = true;
    map(s.film + pixel_dx_, ray.rx_origin, ray.rx_direction);
    map(s.film + pixel_dy_, ray.ry_origin, ray.ry_direction);
    return ray;
  }

  // A fisheye forms a circle; outside it the film stays black (POV-Ray's too).
  bool sees(const Vec2& film) const override {
    if (projection_ != Projection::Fisheye) return true;
    const double x = (film.x - 0.5) * width_, y = (0.5 - film.y) * height_;
    return x * x + y * y <= 0.25;
  }

  Vec3 position() const override { return frame_.position; }
  double pixel_footprint(const Vec3& p) const override {
    return glm::length(p - frame_.position) * radians_per_pixel_;
  }

 private:
  // The ray through a film position: origin and unit direction.
  void map(const Vec2& film, Vec3& origin, Vec3& direction) const {
    const double u = film.x - 0.5, v = 0.5 - film.y;
    origin = frame_.position;
    switch (projection_) {
      case Projection::Fisheye: {
        // Equidistant: the angle from D grows as the distance from the image centre.
        const double x = u * width_, y = v * height_, rho = std::hypot(x, y);
        const double theta = rho * angle_;
        const Vec3 radial = rho > 0 ? (x * r_ + y * u_) / rho : Vec3(0.0);
        direction = std::sin(theta) * radial + std::cos(theta) * d_;
        break;
      }
      case Projection::UltraWide: {
        // A square wrapped onto x^2 + y^2 + z^2 = x^2 y^2 + 1; the vertical angle is the
        // horizontal one times the height over the width.
        const double a = u * angle_, b = v * angle_ * height_ / width_;
        direction = std::sin(a) * r_ + std::sin(b) * u_ + std::cos(a) * std::cos(b) * d_;
        break;
      }
      case Projection::Panoramic: {
        // Longitude and latitude over 180 degrees each, on the ellipsoid of the frame's lengths.
        const double a = u * kPi, e = v * kPi;
        direction = std::sin(a) * std::cos(e) * frame_.right + std::sin(e) * frame_.up +
                    std::cos(a) * std::cos(e) * frame_.forward;
        break;
      }
      case Projection::Cylinder: {
        // Around the axis the angle sweeps; along it the image plane's length, either as a
        // slope from a fixed eye or as the eye itself moving.
        const double across = vertical_ ? u * angle_ : v * angle_;
        const Vec3 around = vertical_ ? r_ : u_;
        const Vec3 along = vertical_ ? u_ * height_ : r_ * width_;
        const double t = vertical_ ? v : u;
        direction = std::sin(across) * around + std::cos(across) * d_;
        if (moving_eye_)
          origin += t * along;
        else
          direction += t * along;
        break;
      }
      case Projection::Spherical: {
        const double a = u * angle_, e = v * vertical_angle_;
        direction = std::sin(a) * std::cos(e) * r_ + std::sin(e) * u_ + std::cos(a) * std::cos(e) * d_;
        break;
      }
    }
    direction = glm::normalize(direction);
  }

  CameraFrame frame_;
  Projection projection_;
  Vec3 r_, u_, d_;
  double width_ = 1, height_ = 1;  // the frame's lengths |R| and |U|
  double angle_ = 0, vertical_angle_ = 0;
  bool vertical_ = true, moving_eye_ = false;
  double radians_per_pixel_ = 0;
  Vec2 pixel_dx_, pixel_dy_;
};

ParamSpec angle_param(double fallback, const char* doc) {
  return {"angle", ParamType::Float, fallback, doc, {0, 360, true, false}};
}

std::vector<ParamSpec> frame_with(std::vector<ParamSpec> own) { return with(std::move(own), CameraFrame::params(false)); }

void add(Registry& registry, const char* name, const char* doc, std::vector<ParamSpec> own,
         Projection projection) {
  registry.add<Camera>(Schema{"camera", name, doc, frame_with(std::move(own))}, [projection](const Params& p) {
    return std::make_unique<WideAngleCamera>(p, projection);
  });
}

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  add(registry, "fisheye",
      "An equidistant fisheye: the angle from the view direction grows with the distance from the image centre, "
      "reaching angle/2 on a circle as wide as the image plane is high; outside it the image is black.",
      {angle_param(180, "Full angle the image circle covers, in degrees (360 sees everything)")}, Projection::Fisheye);
  add(registry, "ultra_wide_angle",
      "A rectangle wrapped onto a sphere-like quartic: angle across the width and angle times height/width down "
      "the height, without the fisheye's circle.",
      {angle_param(180, "Horizontal angle in degrees")}, Projection::UltraWide);
  add(registry, "panoramic",
      "Longitude and latitude each over 180 degrees, on the ellipsoid whose axes are the frame's right, up and "
      "forward vectors (with equal lengths it is spherical 180 by 90).",
      {}, Projection::Panoramic);
  add(registry, "cylinder",
      "A cylindrical projection: angle around the axis (vertical: across the width; horizontal: down the "
      "height) and the image plane's length along it.",
      {angle_param(90, "Angle around the cylinder's axis, in degrees"),
       {"axis", ParamType::String, "vertical", "Direction of the cylinder's axis in the image", {},
        {"vertical", "horizontal"}},
       {"eye", ParamType::String, "fixed",
        "fixed: every ray leaves the eye, sloped along the axis; moving: the eye slides along the axis and the rays "
        "run across it",
        {},
        {"fixed", "moving"}}},
      Projection::Cylinder);
  add(registry, "spherical",
      "Longitude across the width and latitude down the height, as a spherical map has them: an image that "
      "wraps onto a sphere without distortion.",
      {angle_param(360, "Horizontal angle in degrees"),
       {"vertical_angle", ParamType::Float, Default::none(), "Vertical angle in degrees; default half the horizontal",
        {0, 360, true, false}}},
      Projection::Spherical);
}
