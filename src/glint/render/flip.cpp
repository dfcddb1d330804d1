// LDR-FLIP, written from the paper's description (docs/flip.md): a colour difference of the
// images as the eye's contrast sensitivity blurs them, raised where edges or points differ.
#include "glint/render/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace glint {
namespace {

using Vec = std::array<double, 3>;
using Plane = std::vector<double>;
constexpr double kPi = 3.14159265358979323846;

Vec mul(const double (&m)[3][3], const Vec& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// Linear Rec.709 to CIE XYZ and back, D65.
constexpr double kRgbToXyz[3][3] = {
    {0.4124564, 0.3575761, 0.1804375}, {0.2126729, 0.7151522, 0.0721750}, {0.0193339, 0.1191920, 0.9503041}};
constexpr double kXyzToRgb[3][3] = {
    {3.2404542, -1.5371385, -0.4985314}, {-0.9692660, 1.8760108, 0.0415560}, {0.0556434, -0.2040259, 1.0572252}};
const Vec kWhite = mul(kRgbToXyz, {1, 1, 1});

// YCxCz: CIELAB without its cube root, an opponent space in which the eye's contrast sensitivity
// is a linear filter per channel.
Vec xyz_to_ycxcz(const Vec& c) {
  const double x = c[0] / kWhite[0], y = c[1] / kWhite[1], z = c[2] / kWhite[2];
  return {116 * y - 16, 500 * (x - y), 200 * (y - z)};
}
Vec ycxcz_to_xyz(const Vec& c) {
  const double y = (c[0] + 16) / 116, x = y + c[1] / 500, z = y - c[2] / 200;
  return {x * kWhite[0], y * kWhite[1], z * kWhite[2]};
}

// CIELAB with Hunt's adjustment: chroma scaled by lightness, since colour differences are harder
// to see in the dark.
Vec hunt_lab(const Vec& rgb) {
  const Vec c = mul(kRgbToXyz, rgb);
  auto f = [](double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(c[0] / kWhite[0]), fy = f(c[1] / kWhite[1]), fz = f(c[2] / kWhite[2]);
  const double l = 116 * fy - 16;
  return {l, 0.01 * l * 500 * (fx - fy), 0.01 * l * 200 * (fy - fz)};
}

// HyAB: lightness apart, chroma as a Euclidean distance; better than CIEDE for large differences.
double hyab(const Vec& a, const Vec& b) {
  return std::abs(a[0] - b[0]) + std::hypot(a[1] - b[1], a[2] - b[2]);
}

// A 1D kernel on [-radius, radius] and its separable 2D image filter, edges clamped.
struct Kernel {
  std::vector<double> w;
  int radius() const { return int(w.size() / 2); }
};
Plane filter_rows(const Plane& in, int width, int height, const Kernel& k) {
  Plane out(in.size());
  const int r = k.radius();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double s = 0;
      for (int i = -r; i <= r; ++i) s += k.w[size_t(i + r)] * in[size_t(y) * width + std::clamp(x + i, 0, width - 1)];
      out[size_t(y) * width + x] = s;
    }
  return out;
}
Plane filter_columns(const Plane& in, int width, int height, const Kernel& k) {
  Plane out(in.size());
  const int r = k.radius();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double s = 0;
      for (int i = -r; i <= r; ++i) s += k.w[size_t(i + r)] * in[size_t(std::clamp(y + i, 0, height - 1)) * width + x];
      out[size_t(y) * width + x] = s;
    }
  return out;
}
Plane filter(const Plane& in, int width, int height, const Kernel& along_x, const Kernel& along_y) {
  return filter_columns(filter_rows(in, width, height, along_x), width, height, along_y);
}

// The contrast sensitivity of one channel as a sum of two Gaussians in visual angle,
// a1 sqrt(pi/b1) exp(-pi^2 d^2/b1) + a2 sqrt(pi/b2) exp(-pi^2 d^2/b2), on a grid wide enough for
// the widest channel. Each Gaussian is separable; the pair is applied as two filters whose
// weights together sum to 1.
struct Csf {
  double a1, b1, a2, b2;
};
constexpr Csf kCsf[3] = {{1, 0.0047, 0, 1e-5}, {1, 0.0053, 0, 1e-5}, {34.1, 0.04, 13.5, 0.025}};

Plane csf_filter(const Plane& in, int width, int height, const Csf& csf, double ppd) {
  const int radius = int(std::ceil(3 * std::sqrt(0.04 / (2 * kPi * kPi)) * ppd));
  auto gaussian = [&](double b) {
    Kernel k;
    for (int i = -radius; i <= radius; ++i) {
      const double d = i / ppd;
      k.w.push_back(std::exp(-kPi * kPi * d * d / b));
    }
    return k;
  };
  double weight[2] = {0, 0};
  Kernel parts[2] = {gaussian(csf.b1), gaussian(csf.b2)};
  const double amplitude[2] = {csf.a1 * std::sqrt(kPi / csf.b1), csf.a2 * std::sqrt(kPi / csf.b2)};
  for (int p = 0; p < 2; ++p) {
    double s = 0;
    for (const double w : parts[p].w) s += w;
    weight[p] = amplitude[p] * s * s;  // the 2D kernel's sum
  }
  const double total = weight[0] + weight[1];
  Plane out(in.size(), 0.0);
  for (int p = 0; p < 2; ++p) {
    if (weight[p] == 0) continue;
    Kernel k = parts[p];
    double s = 0;
    for (const double w : k.w) s += w;
    for (double& w : k.w) w /= s;
    const Plane f = filter(in, width, height, k, k);
    for (size_t i = 0; i < out.size(); ++i) out[i] += weight[p] / total * f[i];
  }
  return out;
}

// Edges and points: the first and second derivatives of a Gaussian whose width is a feature's
// (0.082 degrees), each normalised so that its positive weights sum to 1 and its negative to -1.
struct FeatureKernels {
  Kernel gaussian, first, second;
};
FeatureKernels feature_kernels(double ppd) {
  const double sigma = 0.5 * 0.082 * ppd;
  const int radius = int(std::ceil(3 * sigma));
  FeatureKernels k;
  for (int i = -radius; i <= radius; ++i) {
    const double g = std::exp(-double(i) * i / (2 * sigma * sigma));
    k.gaussian.w.push_back(g);
    k.first.w.push_back(-i * g);
    k.second.w.push_back((double(i) * i / (sigma * sigma) - 1) * g);
  }
  auto balance = [](Kernel& kernel) {
    double positive = 0, negative = 0;
    for (const double w : kernel.w) (w > 0 ? positive : negative) += w;
    for (double& w : kernel.w) w = w > 0 ? w / positive : w / -negative;
  };
  double s = 0;
  for (const double w : k.gaussian.w) s += w;
  for (double& w : k.gaussian.w) w /= s;
  balance(k.first);
  balance(k.second);
  return k;
}

// The magnitudes of the edge and point responses of a lightness plane in [0, 1].
std::pair<Plane, Plane> features(const Plane& lightness, int width, int height, const FeatureKernels& k) {
  const Plane ex = filter(lightness, width, height, k.first, k.gaussian);
  const Plane ey = filter(lightness, width, height, k.gaussian, k.first);
  const Plane px = filter(lightness, width, height, k.second, k.gaussian);
  const Plane py = filter(lightness, width, height, k.gaussian, k.second);
  Plane edges(lightness.size()), points(lightness.size());
  for (size_t i = 0; i < lightness.size(); ++i) {
    edges[i] = std::hypot(ex[i], ey[i]);
    points[i] = std::hypot(px[i], py[i]);
  }
  return {edges, points};
}

struct Prepared {
  std::array<Plane, 3> hunt;  // Hunt-adjusted CIELAB of the filtered image
  Plane edges, points;
};

Prepared prepare(const RgbImage& image, double ppd, const FeatureKernels& kernels) {
  const int w = image.width, h = image.height;
  const size_t n = size_t(w) * h;
  std::array<Plane, 3> opponent;
  for (auto& p : opponent) p.resize(n);
  Plane lightness(n);
  for (size_t i = 0; i < n; ++i) {
    Vec rgb;
    for (int c = 0; c < 3; ++c) {
      const double v = image.rgb[i * 3 + c];
      rgb[size_t(c)] = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : (v > 0 ? 1.0 : 0.0);
    }
    const Vec y = xyz_to_ycxcz(mul(kRgbToXyz, rgb));
    for (int c = 0; c < 3; ++c) opponent[size_t(c)][i] = y[size_t(c)];
    lightness[i] = (y[0] + 16) / 116;
  }
  Prepared out;
  for (int c = 0; c < 3; ++c) opponent[size_t(c)] = csf_filter(opponent[size_t(c)], w, h, kCsf[c], ppd);
  for (auto& p : out.hunt) p.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Vec rgb = mul(kXyzToRgb, ycxcz_to_xyz({opponent[0][i], opponent[1][i], opponent[2][i]}));
    for (double& v : rgb) v = std::clamp(v, 0.0, 1.0);
    const Vec lab = hunt_lab(rgb);
    for (int c = 0; c < 3; ++c) out.hunt[size_t(c)][i] = lab[size_t(c)];
  }
  std::tie(out.edges, out.points) = features(lightness, w, h, kernels);
  return out;
}

}  // namespace

FlipResult ldr_flip(const RgbImage& reference, const RgbImage& test, double ppd) {
  if (reference.width != test.width || reference.height != test.height)
    throw std::invalid_argument("FLIP needs two images of the same size");
  if (!(ppd > 0)) throw std::invalid_argument("FLIP needs a positive number of pixels per degree");
  const FeatureKernels kernels = feature_kernels(ppd);
  const Prepared r = prepare(reference, ppd, kernels), t = prepare(test, ppd, kernels);

  // Colour differences are compressed (exponent 0.7) and spread so that 95 % of the range goes
  // to the smallest 40 % of differences, the largest being green against blue.
  constexpr double qc = 0.7, pc = 0.4, pt = 0.95, qf = 0.5;
  const double cmax = std::pow(hyab(hunt_lab({0, 1, 0}), hunt_lab({0, 0, 1})), qc);
  FlipResult out;
  const size_t n = size_t(reference.width) * reference.height;
  out.error.resize(n);
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    const double dc =
        std::pow(hyab({r.hunt[0][i], r.hunt[1][i], r.hunt[2][i]}, {t.hunt[0][i], t.hunt[1][i], t.hunt[2][i]}), qc);
    const double colour =
        dc < pc * cmax ? pt / (pc * cmax) * dc : pt + (dc - pc * cmax) / (cmax - pc * cmax) * (1 - pt);
    const double feature =
        std::pow(std::max(std::abs(r.edges[i] - t.edges[i]), std::abs(r.points[i] - t.points[i])) / std::sqrt(2.0), qf);
    const double e = std::pow(colour, 1 - feature);
    out.error[i] = float(e);
    sum += e;
  }
  out.mean = n ? sum / double(n) : 0;
  return out;
}

}  // namespace glint
