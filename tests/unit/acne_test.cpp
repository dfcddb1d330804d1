// Rays leaving a surface never hit it again (shadow acne), at any scale and far from the origin:
// the offset comes from the hit point's error bound, not a fixed epsilon.
#include "test_util.h"

#include "glint/math/sampling.h"

#include <bit>

namespace glint::test {
namespace {

// Shoots rays at the shape from the camera side; for every hit facing the light, the shadow ray
// must reach the light. Returns the fraction of lit hits that were self-shadowed.
double self_shadowed_fraction(const std::string& shape, const Vec3& target, double spread, const Vec3& light_pos,
                              const Vec3& eye, int* lit_count = nullptr) {
  auto scene = single_shape(shape);
  Pcg32 rng(5);
  int lit = 0, shadowed = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 aim = target + spread * (Vec3(rng.next_double(), rng.next_double(), rng.next_double()) * 2.0 - 1.0);
    Ray r;
    r.origin = eye;
    r.direction = glm::normalize(aim - eye);
    Hit h;
    if (!scene->intersect(r, h)) continue;
    LightSample ls;
    ls.position = light_pos;
    ls.wi = glm::normalize(light_pos - h.p);
    if (glm::dot(h.facing_normal(), ls.wi) <= 0) continue;  // genuinely unlit
    ++lit;
    if (scene->transmittance(h, ls).x == 0) ++shadowed;
  }
  if (lit_count) *lit_count = lit;
  return lit ? double(shadowed) / lit : 1.0;
}

TEST(Acne, TinySphere) {
  int lit = 0;
  EXPECT_EQ(self_shadowed_fraction(R"({"type": "sphere", "radius": 1e-3})", Vec3(0), 1e-3, Vec3(1e-2, 2e-2, 3e-2),
                                   Vec3(0, 0, 1e-2), &lit),
            0.0);
  EXPECT_GT(lit, 1000);
}

TEST(Acne, HugeSphere) {
  EXPECT_EQ(self_shadowed_fraction(R"({"type": "sphere", "radius": 1e4})", Vec3(0), 1e4, Vec3(1e5, 2e5, 3e5),
                                   Vec3(0, 0, 1e5)),
            0.0);
}

TEST(Acne, PlaneFarFromTheOrigin) {
  // A mesh quad and a quadric plane (y = 0 clipped to a box) a million units from the origin.
  const std::string quad =
      R"({"type": "mesh", "positions": [-100,0,-100, 100,0,-100, 100,0,100, -100,0,100], "indices": [0,2,1, 0,3,2],
          "transform": [{"translate": [1e6, 0, 1e6]}]})";
  const std::string plane =
      R"({"type": "quadric", "coefficients": [0,0,0, 0,0,0, 0,1,0, 0], "bounds_min": [-100,-1,-100],
          "bounds_max": [100,1,100], "transform": [{"translate": [1e6, 0, 1e6]}]})";
  const Vec3 centre(1e6, 0, 1e6);
  for (const auto& shape : {quad, plane}) {
    int lit = 0;
    EXPECT_EQ(self_shadowed_fraction(shape, centre, 90, centre + Vec3(30, 50, 20), centre + Vec3(0, 40, 120), &lit),
              0.0)
        << shape;
    EXPECT_GT(lit, 1000);
  }
}

TEST(Acne, GrazingLightOnASphere) {
  // Lights almost tangent to the surface are where fixed epsilons fail first.
  EXPECT_EQ(self_shadowed_fraction(R"({"type": "sphere", "radius": 1})", Vec3(0), 1, Vec3(1000, 0, 0), Vec3(0, 0, 10)),
            0.0);
}

}  // namespace
}  // namespace glint::test

namespace glint::test {
namespace {

// The offset origin is p plus the error bound along the normal, rounded one step further away
// with std::nextafter, for every sign and for zero coordinates.
TEST(Acne, OffsetOriginStepsAwayLikeNextafter) {
  Pcg32 rng(5);
  const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-310, -3e5, 7.25};
  for (int i = 0; i < 20000; ++i) {
    Vec3 p, err, n, d;
    for (int a = 0; a < 3; ++a) {
      p[a] = i % 3 == 0 ? values[rng.next_u32() % 7] : (rng.next_double() - 0.5) * std::pow(10.0, int(rng.next_u32() % 12) - 6);
      err[a] = i % 5 == 0 ? 0.0 : std::abs(p[a]) * 1e-15;
      n[a] = rng.next_double() - 0.5;
      d[a] = rng.next_double() - 0.5;
    }
    n = glm::normalize(n);
    Vec3 offset = glm::dot(glm::abs(n), err) * n;
    if (glm::dot(d, n) < 0) offset = -offset;
    const Vec3 got = offset_ray_origin(p, err, n, d);
    for (int a = 0; a < 3; ++a) {
      const double sum = p[a] + offset[a];
      const double want = offset[a] > 0 ? std::nextafter(sum, kInfinity)
                          : offset[a] < 0 ? std::nextafter(sum, -kInfinity) : sum;
      ASSERT_EQ(std::bit_cast<uint64_t>(got[a]), std::bit_cast<uint64_t>(want)) << p[a] << " " << offset[a];
    }
  }
}

}  // namespace
}  // namespace glint::test
