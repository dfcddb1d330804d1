// An environment light: radiance arriving from infinitely far away in every direction, from a
// lat-long (equirectangular) image or a uniform colour. The image is mapped as OpenImageIO maps
// lat-long environments with +y up (src/glint/math/latlong.h): the top row is the zenith (+y), the
// centre column looks along +z, s grows through +x (s = 1/4) and -x (s = 3/4), and `transform`
// (a rotation) turns the whole sky.
//
// Rays that leave the scene see it (Scene::escaped), filtered over their footprint through the
// core TextureSystem's environment lookups when they carry differentials. Light sampling draws
// directions in proportion to the image's brightness times sin(theta) (a piecewise-constant 2D
// distribution over the pixels, pbrt-v4 section 12.5), so the solid-angle pdf is
// p(s, t) / (2 pi^2 sin theta); a uniform environment is sampled uniformly over the sphere.
// Photons leave a disc as wide as the scene's bounding sphere, facing the sampled direction.
//
// The Whitted integrator follows POV-Ray, whose sky_sphere is seen by rays and lights nothing:
// there the environment reaches surfaces only through reflection and refraction.
#include "glint/contract/plugin.h"
#include "glint/kits/shading/area_light.h"
#include "glint/kits/texturing/texture_system.h"
#include "glint/math/distribution.h"
#include "glint/math/latlong.h"
#include "glint/math/sampling.h"
#include "glint/render/scene.h"

#include <stdexcept>

namespace glint {
namespace {

class EnvironmentLight final : public Light {
 public:
  explicit EnvironmentLight(const Params& p)
      : to_world_(p.get_transform("transform")), tint_(p.get_color("color") * p.get_float("scale")) {
    const Mat3 r(to_world_.matrix());
    const Mat3 rrt = r * glm::transpose(r);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (std::abs(rrt[i][j] - (i == j ? 1.0 : 0.0)) > 1e-6 || glm::length(Vec3(to_world_.matrix()[3])) > 0)
          p.fail("transform", "must be a rotation (an environment is infinitely far: no scale or translation)");
    if (!p.has("file")) return;
    const std::filesystem::path path = p.get_path("file");
    try {
      texture_ = &TextureSystem::shared().open(path, p.get_string("colorspace"));
    } catch (const std::exception& e) {
      p.fail("file", e.what());  // names the image and why
    }
    distribution_ = std::make_unique<Distribution2D>(sampling_weights(), texture_->width, texture_->height);
  }

  // Radiance from world direction d (any length), filtered over ddx, ddy when given.
  Color lookup(const Vec3& d, const Vec3& ddx = Vec3(0.0), const Vec3& ddy = Vec3(0.0)) const {
    if (!texture_) return tint_;
    return lookup_local(to_world_.inverse_vector(d), to_world_.inverse_vector(ddx), to_world_.inverse_vector(ddy));
  }
  Color lookup_local(const Vec3& d, const Vec3& ddx = Vec3(0.0), const Vec3& ddy = Vec3(0.0)) const {
    return tint_ * glm::max(TextureSystem::shared().environment(*texture_, d, ddx, ddy), Color(0.0));
  }

  Color escaped(const Ray& ray) const override {
    const double len = glm::length(ray.direction);
    if (!(len > 0)) return Color(0.0);
    const Vec3 d = ray.direction / len;
    if (!ray.has_differentials) return lookup(d);
    // The neighbouring pixels' directions, as changes of the unit direction.
    const auto unit = [](const Vec3& v) { const double l = glm::length(v); return l > 0 ? v / l : v; };
    return lookup(d, unit(ray.rx_direction) - d, unit(ray.ry_direction) - d);
  }

  LightSample sample(const Vec3& p, const Vec2& u) const override {
    LightSample s;
    s.infinite = true;
    if (!distribution_) {
      s.wi = sample_uniform_sphere(u);
      s.pdf = 1 / (4 * kPi);
    } else {
      double pdf_st;
      const Vec2 st = distribution_->sample(u, &pdf_st);
      const double jacobian = latlong_jacobian(st.y);
      if (!(pdf_st > 0) || !(jacobian > 0)) {
        s.pdf = 0;
        return s;
      }
      s.wi = glm::normalize(to_world_.vector(latlong_to_direction(st)));
      s.pdf = pdf_st / jacobian;
    }
    s.position = p + 2 * std::max(radius_, 1.0) * s.wi;
    s.radiance = lookup(s.wi);
    s.irradiance = s.radiance / s.pdf;
    return s;
  }

  double pdf(const Vec3&, const Vec3& wi) const override {
    if (!distribution_) return 1 / (4 * kPi);
    const Vec3 local = to_world_.inverse_vector(wi);
    const double len = glm::length(local);
    if (!(len > 0)) return 0.0;
    const double sin_theta = std::hypot(local.x, local.z) / len;
    if (!(sin_theta > 0)) return 0.0;
    return distribution_->pdf(direction_to_latlong(local)) / (2 * kPi * kPi * sin_theta);
  }

  bool is_delta() const override { return false; }
  Vec3 position() const override { return Vec3(kInfinity); }  // everywhere at infinity

  void preprocess(const Scene& scene) override {
    const Bounds3 b = scene.bounds();
    if (b.empty()) return;
    center_ = 0.5 * (b.lo + b.hi);
    radius_ = 0.5 * glm::length(b.hi - b.lo);
    if (!std::isfinite(radius_)) radius_ = 0;  // an infinite plane: no finite disc to emit from
  }

  // A photon arriving from wi (sampled as sample() does) through a disc of the scene's bounding
  // radius facing wi: flux L(wi) * pi R^2 / pdf(wi) (pbrt-v4 section 12.5.3).
  bool sample_emission(const Vec2& u_position, const Vec2& u_direction, EmissionSample& out) const override {
    if (!(radius_ > 0)) return false;
    const LightSample s = sample(center_, u_direction);
    if (!(s.pdf > 0) || is_black(s.radiance)) return false;
    Vec3 t, b;
    orthonormal_basis(s.wi, t, b);
    const Vec2 d = sample_uniform_disk(u_position);
    out.ray.origin = center_ + radius_ * (s.wi + d.x * t + d.y * b);
    out.ray.direction = -s.wi;
    out.power = s.radiance * (kPi * radius_ * radius_) / s.pdf;
    return true;
  }

  // pi R^2 times the radiance integrated over the sphere (the flux through the scene's disc).
  double power() const override {
    if (!(radius_ > 0)) return 0.0;
    return light_power_of(kPi * radius_ * radius_ * integrated_radiance());
  }

 private:
  // The integral of the radiance over the sphere: from the cells of a fine grid, looked up.
  Color integrated_radiance() const {
    if (!distribution_) return 4 * kPi * tint_;
    const int nu = distribution_->nu(), nv = distribution_->nv();
    Color sum(0.0);
    for (int v = 0; v < nv; ++v) {
      // The exact solid angle of the row of cells: 2 pi (cos theta0 - cos theta1) / nu each.
      const double cell = 2 * kPi * (std::cos(kPi * v / nv) - std::cos(kPi * (v + 1) / nv)) / nu;
      for (int u = 0; u < nu; ++u)
        sum += cell * lookup(to_world_.vector(latlong_to_direction(Vec2((u + 0.5) / nu, (v + 0.5) / nv))));
    }
    return sum;
  }

  // The density of each pixel: the brightness the unfiltered lookup (OpenImageIO's bicubic
  // interpolation, which spreads a sharp sun over its neighbours) returns, integrated over the
  // pixel's solid angle by a k x k grid of lookups: proportional to the power the pixel sends, and
  // positive wherever sampled radiance is (pbrt-v4 does the same with its bilinear lookups).
  std::vector<double> sampling_weights() const {
    const int w = texture_->width, h = texture_->height;
    const int k = std::clamp(int(std::sqrt(4e6 / (double(w) * h))), 1, 4);  // at most ~4M lookups
    std::vector<double> weights(size_t(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double sum = 0;
        for (int j = 0; j < k; ++j)
          for (int i = 0; i < k; ++i) {
            const Vec2 st((x + (i + 0.5) / k) / w, (y + (j + 0.5) / k) / h);
            sum += average(lookup_local(latlong_to_direction(st))) * std::sin(kPi * st.y);
          }
        weights[size_t(y) * w + x] = sum / (k * k);
      }
    return weights;
  }

  Transform to_world_;
  Color tint_;
  std::unique_ptr<Distribution2D> distribution_;
  const TextureFile* texture_ = nullptr;
  Vec3 center_{0.0};
  double radius_ = 0;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Light>(
      Schema{"light", "environment",
             "Light from infinitely far away: a lat-long HDR image (+y up, OpenImageIO's mapping) or a uniform "
             "colour; importance-sampled by brightness.",
             {
                 {"file", ParamType::Path, Default::none(), "Lat-long (equirectangular) image, any format OpenImageIO reads"},
                 {"colorspace", ParamType::String, "auto", "How the file's values are read: auto (8/16-bit sRGB, float linear), sRGB, linear, raw or a colour space of the OpenColorIO config in use ($OCIO or glint's own)"},
                 {"color", ParamType::Color, 1.0, "Radiance without a file; a tint of the image with one", Range::non_negative()},
                 {"scale", ParamType::Float, 1.0, "Radiance multiplier", Range::non_negative()},
                 {"transform", ParamType::Transform, Json::array(), "A rotation of the environment"},
             }},
      [](const Params& p) { return std::make_unique<EnvironmentLight>(p); });
}
