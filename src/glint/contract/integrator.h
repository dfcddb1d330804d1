#pragma once

#include "glint/contract/object.h"
#include "glint/contract/params.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace glint {

class Scene;
class Film;
class BuildContext;

// How a render runs; what it renders (size, samples, seed, the part of the image) is the Film's.
struct RenderOptions {
  std::function<void(double fraction)> progress;  // called from worker threads
  const std::atomic<bool>* cancel = nullptr;  // stop at the next tile
  // A render that can stop and go on later. An integrator that renders by tiles sizes this to
  // its tile count and marks each tile the film holds with 1; tiles marked on entry (an
  // interrupted render's, already in the film) are skipped. Left empty, the render cannot resume.
  std::vector<uint8_t>* tiles = nullptr;
};

// The light transport a scene has and an integrator covers, as features of the scene (Heckbert's
// path notation in comments). An integrator that lacks a feature the scene has misses paths.
enum Transport : unsigned {
  kTransportDeltaLights = 1u << 0,   // E S* D L with point, spot and directional lights
  kTransportAreaLights = 1u << 1,    // soft shadows: L sampled over an area
  kTransportGlossy = 1u << 2,        // G lobes (rough mirror and glass, highlights sampled)
  kTransportLens = 1u << 3,          // depth of field
  kTransportMotion = 1u << 4,        // motion blur
  kTransportCaustics = 1u << 5,      // L S+ D: light focused by specular surfaces onto diffuse ones
  kTransportInterreflection = 1u << 6,  // D D: diffuse surfaces lighting each other
  kTransportEnvironment = 1u << 7,   // light from an environment map
};

// The name of one Transport bit, as tools see it ("caustics"); "" for a bit that means nothing.
const char* transport_feature_name(unsigned bit);

class Integrator : public Object {
 public:
  static constexpr PluginKind kKind = PluginKind::Integrator;
  virtual void render(const Scene& scene, Film& film, const RenderOptions& options) const = 0;
  virtual std::string name() const = 0;
  // The Transport features this integrator renders (a bit mask): what its schema declares.
  virtual unsigned transport() const { return declared_transport_; }
  void apply_base_params(const Params& p) { declared_transport_ = p.schema().coverage.transport; }
  // Called once by the builder when the scene is complete (shapes and lights built, acceleration
  // structure committed), before any render: an integrator that picks its method from the scene
  // (auto) does it here, building what it needs through context.registry().
  virtual void prepare(const Scene& /*scene*/, BuildContext& /*context*/) {}

 private:
  unsigned declared_transport_ = 0;
};

}  // namespace glint
