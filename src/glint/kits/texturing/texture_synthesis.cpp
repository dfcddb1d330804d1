#include "glint/kits/texturing/texture_synthesis.h"

#include "glint/render/image_io.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace glint {
namespace {

uint64_t splitmix(uint64_t v) {
  v += 0x9e3779b97f4a7c15ULL;
  v = (v ^ (v >> 30)) * 0xbf58476d1ce4e5b9ULL;
  v = (v ^ (v >> 27)) * 0x94d049bb133111ebULL;
  return v ^ (v >> 31);
}

int wrap_index(int i, int n) { return ((i % n) + n) % n; }

// One level of the Gaussian pyramid: the binomial filter [1 4 6 4 1] / 16 (edges clamped), then
// every other pixel.
RgbImage downsample(const RgbImage& in) {
  static constexpr float kTaps[5] = {1 / 16.f, 4 / 16.f, 6 / 16.f, 4 / 16.f, 1 / 16.f};
  RgbImage rows{(in.width + 1) / 2, in.height, std::vector<float>(size_t((in.width + 1) / 2) * in.height * 3)};
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < rows.width; ++x)
      for (int k = 0; k < 5; ++k) {
        const float* s = in.pixel(std::clamp(2 * x + k - 2, 0, in.width - 1), y);
        for (int c = 0; c < 3; ++c) rows.pixel(x, y)[c] += kTaps[k] * s[c];
      }
  RgbImage out{rows.width, (in.height + 1) / 2, std::vector<float>(size_t(rows.width) * ((in.height + 1) / 2) * 3)};
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int k = 0; k < 5; ++k) {
        const float* s = rows.pixel(x, std::clamp(2 * y + k - 2, 0, in.height - 1));
        for (int c = 0; c < 3; ++c) out.pixel(x, y)[c] += kTaps[k] * s[c];
      }
  return out;
}

// Bilinear resampling to width x height (pixel centres aligned), wrapping when tileable: the
// coarse level's result as the next level's start.
RgbImage upsample(const RgbImage& in, int width, int height, bool wrap) {
  RgbImage out{width, height, std::vector<float>(size_t(width) * height * 3)};
  const auto fetch = [&](int x, int y) {
    return in.pixel(wrap ? wrap_index(x, in.width) : std::clamp(x, 0, in.width - 1),
                    wrap ? wrap_index(y, in.height) : std::clamp(y, 0, in.height - 1));
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double sx = (x + 0.5) * in.width / width - 0.5, sy = (y + 0.5) * in.height / height - 0.5;
      const int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
      const float fx = float(sx - x0), fy = float(sy - y0);
      const float *a = fetch(x0, y0), *b = fetch(x0 + 1, y0), *c = fetch(x0, y0 + 1), *d = fetch(x0 + 1, y0 + 1);
      for (int k = 0; k < 3; ++k)
        out.pixel(x, y)[k] = (1 - fy) * ((1 - fx) * a[k] + fx * b[k]) + fy * ((1 - fx) * c[k] + fx * d[k]);
    }
  return out;
}

// Corners of the neighbourhoods along one axis, spaced `step` apart; without wrapping the last one
// ends at the edge so every pixel is covered.
std::vector<int> grid_positions(int n, int size, int step, bool wrap) {
  std::vector<int> out;
  if (wrap) {
    for (int p = 0; p < n; p += step) out.push_back(p);
    return out;
  }
  for (int p = 0; p + size <= n; p += step) out.push_back(p);
  if (out.back() + size < n) out.push_back(n - size);
  return out;
}

// For each pixel along an axis, the neighbourhoods covering it and its offset inside them.
struct Cover {
  int patch, offset;
};
std::vector<std::vector<Cover>> coverage(const std::vector<int>& positions, int n, int size, bool wrap) {
  std::vector<std::vector<Cover>> out(static_cast<size_t>(n));
  for (int i = 0; i < int(positions.size()); ++i)
    for (int d = 0; d < size; ++d) out[size_t(wrap ? wrap_index(positions[i] + d, n) : positions[i] + d)].push_back({i, d});
  return out;
}

// Kwatra's robust energy of one neighbourhood, rho(t) = t^(r/2) for its squared distance t, made
// linear (its tangent) below `floor` so that exact copies keep a finite weight; still concave, which
// is what makes reweighted least squares a descent method.
struct RobustNorm {
  double half_r, floor;
  double energy(double t) const {
    return t >= floor ? std::pow(t, half_r) : std::pow(floor, half_r) * (1 + half_r * (t / floor - 1));
  }
  double weight(double t) const { return std::pow(std::max(t, floor), half_r - 1); }  // rho'(t) / (r / 2)
};

// Neighbourhood sizes of one level: the finest level's sizes halved per level below it, at least
// 2, at most half the example's and all of the output's smaller side; largest first, each once.
std::vector<int> level_patch_sizes(const std::vector<int>& finest, int scale_down, const RgbImage& example, int w, int h) {
  const int cap = std::min(std::min(example.width, example.height) / 2, std::min(w, h));
  std::vector<int> out;
  for (int s : finest) {
    const int size = std::clamp(s >> scale_down, 2, std::max(cap, 2));
    if (std::find(out.begin(), out.end(), size) == out.end()) out.push_back(size);
  }
  std::sort(out.rbegin(), out.rend());
  return out;
}

// The coarsest level starts from example neighbourhoods at random places, side by side.
RgbImage random_patches(const RgbImage& example, int width, int height, int size, uint64_t seed) {
  RgbImage out{width, height, std::vector<float>(size_t(width) * height * 3)};
  uint64_t k = 0;
  for (int y0 = 0; y0 < height; y0 += size)
    for (int x0 = 0; x0 < width; x0 += size) {
      const uint64_t r = splitmix(seed ^ splitmix(++k));
      const int ex = int((r & 0xffffffff) % uint64_t(example.width - size + 1));
      const int ey = int((r >> 32) % uint64_t(example.height - size + 1));
      for (int y = y0; y < std::min(y0 + size, height); ++y)
        for (int x = x0; x < std::min(x0 + size, width); ++x)
          std::copy_n(example.pixel(ex + x - x0, ey + y - y0), 3, out.pixel(x, y));
    }
  return out;
}

// One (level, neighbourhood size) stage of the optimisation on `x`, in place.
class Stage {
 public:
  Stage(const RgbImage& example, RgbImage& x, int size, bool wrap, const RobustNorm& norm)
      : example_(example), x_(x), size_(size), wrap_(wrap), norm_(norm),
        gx_(grid_positions(x.width, size, std::max(1, size / 4), wrap)),
        gy_(grid_positions(x.height, size, std::max(1, size / 4), wrap)),
        cover_x_(coverage(gx_, x.width, size, wrap)), cover_y_(coverage(gy_, x.height, size, wrap)),
        match_(gx_.size() * gy_.size()), ssd_(match_.size()) {}

  size_t patch_count() const { return match_.size(); }

  // E-step: every output neighbourhood's nearest example neighbourhood; returns the energy.
  double match() {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, match_.size()), [&](const tbb::blocked_range<size_t>& r) {
      std::vector<float> patch(size_t(size_) * size_ * 3);
      for (size_t p = r.begin(); p != r.end(); ++p) {
        copy_patch(x_, gx_[p % gx_.size()], gy_[p / gx_.size()], size_, wrap_, patch.data());
        match_[p] = find_nearest_patch(example_, patch.data(), size_);
      }
    });
    return distances();
  }

  // M-step: each pixel the weighted average of the matched neighbourhoods covering it, weights
  // from the current distances; `rounds` reweightings. Returns the energy after the last.
  double blend(int rounds) {
    double energy = 0;
    for (int round = 0; round < rounds; ++round) {
      std::vector<double> weight(match_.size());
      for (size_t p = 0; p < match_.size(); ++p) weight[p] = norm_.weight(ssd_[p]);
      tbb::parallel_for(tbb::blocked_range<int>(0, x_.height), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y != rows.end(); ++y)
          for (int x = 0; x < x_.width; ++x) {
            double sum[3] = {0, 0, 0}, total = 0;
            for (const Cover& cy : cover_y_[size_t(y)])
              for (const Cover& cx : cover_x_[size_t(x)]) {
                const size_t p = size_t(cy.patch) * gx_.size() + size_t(cx.patch);
                const float* z = example_.pixel(match_[p].x + cx.offset, match_[p].y + cy.offset);
                for (int c = 0; c < 3; ++c) sum[c] += weight[p] * z[c];
                total += weight[p];
              }
            for (int c = 0; c < 3; ++c) x_.pixel(x, y)[c] = float(sum[c] / total);
          }
      });
      energy = distances();
    }
    return energy;
  }

 private:
  // |x_p - z_p|^2 of every neighbourhood for the current matches, and E (summed in a fixed order).
  double distances() {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, match_.size()), [&](const tbb::blocked_range<size_t>& r) {
      std::vector<float> patch(size_t(size_) * size_ * 3);
      for (size_t p = r.begin(); p != r.end(); ++p) {
        copy_patch(x_, gx_[p % gx_.size()], gy_[p / gx_.size()], size_, wrap_, patch.data());
        double ssd = 0;
        for (int v = 0; v < size_; ++v) {
          const float* z = example_.pixel(match_[p].x, match_[p].y + v);
          for (int i = 0; i < size_ * 3; ++i) {
            const double d = double(patch[size_t(v) * size_ * 3 + i]) - z[i];
            ssd += d * d;
          }
        }
        ssd_[p] = ssd;
      }
    });
    double energy = 0;
    for (double t : ssd_) energy += norm_.energy(t);
    return energy;
  }

  const RgbImage& example_;
  RgbImage& x_;
  int size_;
  bool wrap_;
  RobustNorm norm_;
  std::vector<int> gx_, gy_;
  std::vector<std::vector<Cover>> cover_x_, cover_y_;
  std::vector<PatchMatch> match_;
  std::vector<double> ssd_;
};

}  // namespace

void copy_patch(const RgbImage& image, int x, int y, int size, bool wrap, float* out) {
  for (int v = 0; v < size; ++v) {
    const int row = wrap ? wrap_index(y + v, image.height) : y + v;
    if (!wrap || x + size <= image.width) {
      std::copy_n(image.pixel(wrap ? wrap_index(x, image.width) : x, row), size * 3, out + size_t(v) * size * 3);
      continue;
    }
    for (int u = 0; u < size; ++u) std::copy_n(image.pixel(wrap_index(x + u, image.width), row), 3, out + (size_t(v) * size + u) * 3);
  }
}

PatchMatch find_nearest_patch(const RgbImage& example, const float* patch, int size) {
  PatchMatch best{0, 0, INFINITY};
  const int n = size * 3;
  for (int ey = 0; ey + size <= example.height; ++ey)
    for (int ex = 0; ex + size <= example.width; ++ex) {
      double ssd = 0;
      for (int v = 0; v < size && ssd < best.ssd; ++v) {
        const float* a = patch + size_t(v) * n;
        const float* b = example.pixel(ex, ey + v);
        float lanes[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // independent sums the compiler can vectorise
        int i = 0;
        for (; i + 8 <= n; i += 8)
          for (int k = 0; k < 8; ++k) lanes[k] += (a[i + k] - b[i + k]) * (a[i + k] - b[i + k]);
        for (; i < n; ++i) lanes[0] += (a[i] - b[i]) * (a[i] - b[i]);
        ssd += double(lanes[0] + lanes[1] + lanes[2] + lanes[3]) + double(lanes[4] + lanes[5] + lanes[6] + lanes[7]);
      }
      if (ssd < best.ssd) best = {ex, ey, ssd};
    }
  return best;
}

SynthesisResult synthesize_texture(const RgbImage& example, const SynthesisOptions& o, const SynthesisProgress& progress) {
  if (example.width <= 0 || example.height <= 0) throw std::invalid_argument("the example is empty");
  if (o.width <= 0 || o.height <= 0)
    throw std::invalid_argument("the size must be positive, not " + std::to_string(o.width) + "x" + std::to_string(o.height));
  if (o.levels < 1) throw std::invalid_argument("levels must be at least 1");
  if (o.iterations < 1 || o.blend_iterations < 1) throw std::invalid_argument("iterations must be at least 1");
  if (o.patch_sizes.empty()) throw std::invalid_argument("no neighbourhood sizes");
  if (!(o.robust_exponent > 0 && o.robust_exponent <= 2)) throw std::invalid_argument("the robust exponent must be in (0, 2]");

  // Pyramids, finest first.
  std::vector<RgbImage> examples{example};
  std::vector<std::pair<int, int>> sizes{{o.width, o.height}};
  for (int l = 1; l < o.levels; ++l) {
    examples.push_back(downsample(examples.back()));
    sizes.push_back({(sizes.back().first + 1) / 2, (sizes.back().second + 1) / 2});
  }
  const RgbImage& coarsest = examples.back();
  if (std::min(coarsest.width, coarsest.height) < 8 || std::min(sizes.back().first, sizes.back().second) < 4)
    throw std::invalid_argument(std::to_string(o.levels) + " levels leave a " + std::to_string(coarsest.width) + "x" +
                                std::to_string(coarsest.height) + " example and a " + std::to_string(sizes.back().first) +
                                "x" + std::to_string(sizes.back().second) +
                                " output at the coarsest level (at least 8 and 4 px are needed): use fewer levels");

  // The work of each stage, estimated as neighbourhoods x candidates x values, for progress.
  std::vector<std::vector<int>> stage_sizes(size_t(o.levels));
  double total = 0, done = 0;
  for (int l = o.levels - 1; l >= 0; --l) {
    const RgbImage& ex = examples[size_t(l)];
    stage_sizes[size_t(l)] = level_patch_sizes(o.patch_sizes, l, ex, sizes[size_t(l)].first, sizes[size_t(l)].second);
    for (int s : stage_sizes[size_t(l)])
      total += double(sizes[size_t(l)].first) * sizes[size_t(l)].second * 16.0 / (s * s) *
               double(ex.width - s + 1) * (ex.height - s + 1) * s * s * o.iterations;
  }

  SynthesisResult result;
  const int top = o.levels - 1;
  RgbImage x = random_patches(examples[size_t(top)], sizes[size_t(top)].first, sizes[size_t(top)].second,
                              stage_sizes[size_t(top)].front(), o.seed);
  for (int l = top; l >= 0; --l) {
    const RgbImage& ex = examples[size_t(l)];
    if (l != top) x = upsample(x, sizes[size_t(l)].first, sizes[size_t(l)].second, o.tileable);
    for (int s : stage_sizes[size_t(l)]) {
      // Below a mean squared difference of 1e-6 per value a neighbourhood counts as an exact copy.
      const RobustNorm norm{o.robust_exponent / 2, 1e-6 * s * s * 3};
      Stage stage(ex, x, s, o.tileable, norm);
      for (int it = 0; it < o.iterations; ++it) {
        SynthesisStep step{top - l, o.levels, s, it, 0, 0};
        step.matched_energy = stage.match();
        step.energy = stage.blend(o.blend_iterations);
        result.steps.push_back(step);
        done += double(stage.patch_count()) * (ex.width - s + 1) * (ex.height - s + 1) * s * s;
        if (progress) progress(step, std::min(1.0, done / total));
      }
    }
  }
  result.image = std::move(x);
  return result;
}

}  // namespace glint
