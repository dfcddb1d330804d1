// The light transport a scene has, in Heckbert's path notation (Heckbert 1990, "Adaptive radiosity
// textures for bidirectional ray tracing"): E the eye, L a light, and between them S (a delta
// specular bounce), G (a glossy lobe that is sampled) and D (a diffuse surface). Whitted ray
// tracing renders E S* D L; caustics are L S+ D; the features (Transport bits) say what else a
// method must sample: area lights, lens, motion.
//
// Everything but caustics follows from the parts of the scene (lights, each shape's material
// lobes, the camera, moving shapes). Caustics are found by a heuristic: a few hundred rays from
// each light that can emit photons towards each specular shape, followed through its delta lobes
// until they land on a diffuse surface. Deterministic, cheap, and may miss a caustic that only a
// rare ray finds (a tiny mirror far from the light); it never reports one that no ray made.
#pragma once

#include "glint/contract/plugin.h"

#include <string>
#include <vector>

namespace glint {

class Scene;

// A specular shape that light reaches and focuses onto a diffuse one.
struct CausticPath {
  int light = 0;      // index in Scene::lights()
  int specular = 0;   // index in Scene::shapes()
  int receiver = 0;   // index in Scene::shapes()
};

struct TransportSignature {
  unsigned features = 0;  // Transport bits (integrator.h)
  std::string paths;      // Heckbert notation, e.g. "E S* D S+ L"

  // Which parts of the scene make each feature: descriptions like `glass sphere "ball"` or
  // `rect light #1`, in scene order.
  std::vector<std::string> delta_lights, area_lights, environment_lights;
  std::vector<std::string> specular, glossy, diffuse, moving;
  std::vector<std::string> caustics;  // `glass sphere "ball" over diffuse "floor"`
  std::vector<std::string> caustics_short;  // `caustics of "ball" on "floor"`
  bool lens = false;

  // What makes one feature, e.g. for kTransportCaustics `glass sphere "ball" over diffuse
  // "floor"` (several joined by "; "); "" if the scene lacks it.
  std::string evidence(unsigned feature) const;
  // One line: the paths, then the evidence of every feature beyond delta lights.
  std::string describe() const;
};

struct SignatureOptions {
  // Diffuse interreflection (D D) is inferred where a diffuse surface has no ambient term standing
  // in for it (physically based materials, or no ambient light) and diffuse surfaces can light
  // each other; POV-Ray-style scenes, whose ambient term stands in, have it only when asked.
  bool interreflection = false;
  int caustic_rays_per_pair = 64;  // rays from each photon-emitting light to each specular shape
};

TransportSignature transport_signature(const Scene& scene, const SignatureOptions& options = {});

// The paths a method covering `covered` (Transport bits) misses in this scene, e.g. `L S+ D paths
// (caustics of "ball" on "floor")`, several joined by " and "; "" when it misses none.
std::string missing_paths(const TransportSignature& signature, unsigned covered);

// The integrators that declare what they cover (Schema::coverage), cheapest first, ties by name:
// the order the auto integrator tries them in. No integrator is named here: a plugin that declares
// its coverage takes part.
std::vector<const Registry::Entry*> integrators_by_cost(const Registry& registry);
// The cheapest of those whose declared transport holds every feature; null if none does.
const Registry::Entry* cheapest_integrator(const Registry& registry, unsigned features);

}  // namespace glint
