#include "glint/render/ray_counts.h"

#include <deque>
#include <mutex>

namespace glint {
namespace {

// Every thread's counters, kept after the thread ends (a deque: their addresses never move).
struct Registry {
  std::mutex mutex;
  std::deque<detail::ThreadRayCounts> threads;
};
Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

detail::ThreadRayCounts& detail::this_thread_ray_counts() {
  // initial-exec: libglint is loaded with the program, so its thread-local block is a fixed
  // offset and reading it costs no call.
  static thread_local __attribute__((tls_model("initial-exec"))) ThreadRayCounts* mine = nullptr;
  if (!mine) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    mine = &r.threads.emplace_back();
  }
  return *mine;
}

RayCounts ray_counts() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  RayCounts sum;
  for (const auto& t : r.threads) {
    sum.closest += t.closest.load(std::memory_order_relaxed);
    sum.shadow += t.shadow.load(std::memory_order_relaxed);
  }
  return sum;
}

}  // namespace glint
