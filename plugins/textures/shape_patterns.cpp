// POV-Ray's patterns of one closed formula, as its documentation defines them (section 3.4.7.1):
// onion, mod(|q|, 1), concentric shells one unit thick; spherical, 1 - min(1, |q|); cylindrical,
// 1 - min(1, distance from the y axis); planar, 1 - min(1, |y|); boxed, 1 - min(1, max(|x|, |y|,
// |z|)); radial, the turn about +y from +x towards -z (0.25 at -z, 0.5 at -x, 0.75 at +z);
// leopard, ((sin x + sin y + sin z) / 3)^2, round spots on a cubic lattice. Each through the
// colour pipeline with a ramp wave, turbulence moving the point first.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"


namespace glint {
namespace {

using Shape = double (*)(const Vec3&);

double onion(const Vec3& q) { return std::fmod(glm::length(q), 1.0); }
double spherical(const Vec3& q) { return 1 - std::min(1.0, glm::length(q)); }
double cylindrical(const Vec3& q) { return 1 - std::min(1.0, std::sqrt(q.x * q.x + q.z * q.z)); }
double planar(const Vec3& q) { return 1 - std::min(1.0, std::abs(q.y)); }
double boxed(const Vec3& q) { return 1 - std::min(1.0, std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)})); }
double leopard(const Vec3& q) {
  const double s = (std::sin(q.x) + std::sin(q.y) + std::sin(q.z)) / 3;
  return s * s;
}
double radial(const Vec3& q) {
  const double turn = std::atan2(-q.z, q.x) / (2 * kPi);
  return turn < 0 ? turn + 1 : turn;
}

class ShapePattern final : public SolidPattern {
 public:
  ShapePattern(const Params& p, Shape shape) : SolidPattern(p), shape_(shape), warp_(get_turbulence_warp(p)) {}

 private:
  double value(const Vec3& q) const override { return shape_(warp_(q)); }

  Shape shape_;
  TurbulenceWarp warp_;
};

void add(Registry& registry, const char* name, const char* doc, Shape shape) {
  std::vector<ParamSpec> own;
  for (const ParamSpec& s : turbulence_warp_params("How far turbulence moves the point first (POV-Ray's turbulence)"))
    own.push_back(s);
  registry.add<Texture>(Schema{"texture", name, doc, solid_pattern_params(own, "ramp", 1.0, true)},
                        [shape](const Params& p) { return std::make_unique<ShapePattern>(p, shape); });
}

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  add(registry, "onion", "POV-Ray's onion: concentric spherical shells, one unit thick, about the origin.", onion);
  add(registry, "spherical", "POV-Ray's spherical: 1 at the origin down to 0 at distance 1 and beyond.", spherical);
  add(registry, "cylindrical", "POV-Ray's cylindrical: 1 on the y axis down to 0 at distance 1 and beyond.",
      cylindrical);
  add(registry, "planar", "POV-Ray's planar: 1 on the x-z plane down to 0 at height 1 and beyond.", planar);
  add(registry, "boxed", "POV-Ray's boxed: 1 at the origin down to 0 on the cube of half-size 1 and beyond.", boxed);
  add(registry, "leopard", "POV-Ray's leopard: ((sin x + sin y + sin z) / 3)^2, round spots in a cubic lattice.",
      leopard);
  add(registry, "radial", "POV-Ray's radial: the turn about +y, from +x (0) through -z (0.25).", radial);
}
