// POV-Ray's hexagon pattern: hexagonal rods along y, of side 1, tiling the x-z plane in three
// colours. color1's hexagon is centred on the origin, color2's lies next to it in +z and color3's
// to either side, in the pattern's own frame (`transform` places it in object space).
//
// The centres form a lattice of a = (0, sqrt 3) and b = (3/2, sqrt 3 / 2) in (x, z); a point
// takes the nearest centre i a + j b (the hexagon is that centre's Voronoi cell), and its colour
// is (i + 2 j) mod 3, which gives each of the six neighbours a colour other than the centre's.
#include "glint/contract/plugin.h"

namespace glint {
namespace {

class Hexagon final : public Texture {
 public:
  explicit Hexagon(const Params& p)
      : colors_{p.get_texture("color1"), p.get_texture("color2"), p.get_texture("color3")},
        transform_(p.get_transform("transform")) {}

  Color evaluate(const Hit& hit) const override { return colors_[cell(transform_.inverse_point(hit.p_object))]->evaluate(hit); }

  // Which of the three colours holds the point q of the pattern's frame.
  static int cell(const Vec3& q) {
    const double s3 = std::sqrt(3.0);
    // Lattice coordinates of q: x = 3/2 j, z = sqrt 3 (i + j / 2).
    const double j = q.x / 1.5, i = q.z / s3 - j / 2;
    const double i0 = std::floor(i), j0 = std::floor(j);
    // The rhombus of centres around q holds its nearest centre at a corner (its two triangles are
    // equilateral, so their corners' Voronoi cells cover them).
    double best = kInfinity, bi = 0, bj = 0;
    for (int di = 0; di < 2; ++di)
      for (int dj = 0; dj < 2; ++dj) {
        const double ci = i0 + di, cj = j0 + dj;
        const double dx = q.x - 1.5 * cj, dz = q.z - s3 * (ci + cj / 2);
        const double d2 = dx * dx + dz * dz;
        if (d2 < best) best = d2, bi = ci, bj = cj;
      }
    const double k = std::fmod(bi + 2 * bj, 3.0);
    return int(k < 0 ? k + 3 : k);
  }

 private:
  std::shared_ptr<const Texture> colors_[3];
  Transform transform_;  // the pattern's frame in object space
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "hexagon", "Hexagonal rods of side 1 along y in three colours (POV-Ray's hexagon).",
             {
                 {"color1", ParamType::Texture, Default::vec(0, 0, 1), "Colour of the hexagon at the origin",
                  Range::non_negative()},
                 {"color2", ParamType::Texture, Default::vec(0, 1, 0), "Colour of its neighbour in +z",
                  Range::non_negative()},
                 {"color3", ParamType::Texture, Default::vec(1, 0, 0), "Colour of its neighbours to either side",
                  Range::non_negative()},
                 {"transform", ParamType::Transform, Json::array(),
                  "Moves, turns or stretches the pattern in object space (steps in the order written)"},
             }},
      [](const Params& p) { return std::make_unique<Hexagon>(p); });
}
