#include "glint/kits/shading/photon_tracing.h"

#include "glint/math/sampling.h"
#include "glint/render/accel.h"
#include "glint/render/scene.h"

#include <tbb/parallel_for.h>

namespace glint {
namespace {

constexpr uint64_t kPhotonsPerBlock = 4096;

// Picks a light in proportion to its power: the index, and the probability it had.
struct LightChoice {
  std::vector<const Light*> lights;
  std::vector<double> cdf;  // cumulative, ending at 1

  explicit LightChoice(const Scene& scene) {
    double total = 0;
    for (const auto& l : scene.lights()) {
      const double p = l->power();
      if (!(p > 0) || !std::isfinite(p)) continue;  // POV-Ray's no-falloff lights emit no photons
      lights.push_back(l.get());
      total += p;
      cdf.push_back(total);
    }
    for (double& c : cdf) c /= total;
  }
  int pick(double u, double& probability) const {
    const int i = int(std::lower_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
    const int last = int(cdf.size()) - 1;
    const int chosen = std::min(i, last);
    probability = cdf[chosen] - (chosen > 0 ? cdf[chosen - 1] : 0.0);
    return chosen;
  }
};

// One photon's path: stored at every non-specular surface it meets after a specular bounce, and
// carried on along one specular branch chosen with probability max_component(weight) (Russian
// roulette and Fresnel-weighted choice in one: the flux stays unbiased and never grows).
void trace_photon(const Scene& scene, Ray ray, Color power, Sampler& sampler, int max_bounces,
                  std::vector<Photon>& out) {
  for (int bounces = 0; bounces <= max_bounces; ++bounces) {
    Hit hit;
    if (!scene.intersect(ray, hit)) return;
    const Material* m = hit.material;
    if (!m) return;
    if (!hit.front_face && m->has_interior_absorption())
      power *= m->interior_transmittance(hit.t * glm::length(ray.direction));
    if (bounces > 0 && (m->lobes() & (kLobeDiffuse | kLobeGlossy))) {
      Photon ph;
      ph.position = glm::vec3(hit.p);
      ph.direction = glm::vec3(hit.wo);
      ph.power = glm::vec3(power);
      out.push_back(ph);
    }
    SpecularBranch branches[2];
    const int count = m->specular_branches(hit, hit.wo, branches);
    if (count == 0 || bounces == max_bounces) return;
    double p[2] = {0, 0}, total = 0;
    for (int i = 0; i < count; ++i) total += p[i] = std::max(0.0, max_component(branches[i].weight));
    if (total > 1)
      for (int i = 0; i < count; ++i) p[i] /= total;
    const double u = sampler.get_1d();
    int chosen = -1;
    double cumulative = 0;
    for (int i = 0; i < count && chosen < 0; ++i)
      if (u < (cumulative += p[i])) chosen = i;
    if (chosen < 0 || p[chosen] <= 0) return;  // absorbed
    power *= branches[chosen].weight / p[chosen];
    ray = hit.spawn(branches[chosen].direction);
  }
}

}  // namespace

CausticPhotons trace_caustic_photons(const Scene& scene, const CausticPhotonOptions& options) {
  CausticPhotons result;
  const LightChoice choice(scene);
  if (choice.lights.empty() || options.photons == 0) return result;
  for (const Light* l : choice.lights) result.emitted_power += l->power();

  const uint64_t n = options.photons;
  const uint64_t blocks = (n + kPhotonsPerBlock - 1) / kPhotonsPerBlock;
  std::vector<std::vector<Photon>> stored(blocks);
  const uint64_t seed = hash_combine(options.seed, 0x70686f746f6e73ULL);  // photons and pixels differ
  tbb::parallel_for(uint64_t(0), blocks, [&](uint64_t block) {
    enable_fast_float_mode();
    if (options.cancel && options.cancel->load()) return;
    for (uint64_t i = block * kPhotonsPerBlock; i < std::min(n, (block + 1) * kPhotonsPerBlock); ++i) {
      // The photon index is the sample index: emission positions and directions of the whole
      // pass form one stratified (0,2)-sequence.
      Sampler sampler(seed, int(i >> 32), -1, uint32_t(i), uint32_t(std::min<uint64_t>(n, UINT32_MAX)));
      const Vec2 u_position = sampler.get_2d(), u_direction = sampler.get_2d();
      double probability = 1;
      const Light* light = choice.lights[choice.pick(sampler.get_1d(), probability)];
      EmissionSample e;
      if (!light->sample_emission(u_position, u_direction, e) || is_black(e.power)) continue;
      trace_photon(scene, e.ray, e.power / (probability * double(n)), sampler, options.max_bounces, stored[block]);
    }
  });
  size_t total = 0;
  for (const auto& s : stored) total += s.size();
  std::vector<Photon> all;
  all.reserve(total);
  for (auto& s : stored) all.insert(all.end(), s.begin(), s.end());
  result.map = PhotonMap(std::move(all));
  return result;
}

}  // namespace glint
