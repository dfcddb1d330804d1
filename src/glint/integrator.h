#pragma once

#include "glint/object.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

namespace glint {

class Scene;
class Film;

struct RenderOptions {
  uint64_t seed = 0;
  int spp = 1;
  std::function<void(double fraction)> progress;  // called from worker threads
  const std::atomic<bool>* cancel = nullptr;
};

class Integrator : public Object {
 public:
  static constexpr PluginKind kKind = PluginKind::Integrator;
  virtual void render(const Scene& scene, Film& film, const RenderOptions& options) const = 0;
  virtual std::string name() const = 0;
};

}  // namespace glint
