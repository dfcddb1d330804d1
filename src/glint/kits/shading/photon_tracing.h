// The light pass of caustic photon mapping (Arvo 1986, "Backward ray tracing"; Jensen 1996):
// photons leave the lights, chosen in proportion to their power, follow delta-specular lobes
// only, and are stored where they land on a surface with non-delta lobes after at least one
// specular bounce: the paths L S+ D that a Whitted eye pass cannot find.
#pragma once

#include "glint/kits/shading/photon_map.h"

#include <atomic>
#include <cstdint>

namespace glint {

class Scene;

struct CausticPhotonOptions {
  uint64_t photons = 100000;  // emitted, over all lights
  int max_bounces = 16;       // specular bounces before a photon is dropped
  uint64_t seed = 0;          // photon i draws its numbers from (seed, i) alone
  const std::atomic<bool>* cancel = nullptr;
};

struct CausticPhotons {
  PhotonMap map;
  double emitted_power = 0;  // Light::power() summed over the lights that emit photons
};

// Deterministic at any thread count: photon i's path depends on (seed, i) only, and photons are
// gathered in index order. Each stored photon carries flux, so that a density estimate
// sum(Phi_p K(d / r)) / r^2 is irradiance in the units of LightSample::irradiance.
CausticPhotons trace_caustic_photons(const Scene& scene, const CausticPhotonOptions& options);

}  // namespace glint
