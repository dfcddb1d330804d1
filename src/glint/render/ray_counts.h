// The ray queries made, by kind, for --stats: counted per thread, so that counting shares no
// cache line on the hot path, and summed when read.
#pragma once

#include <atomic>
#include <cstdint>

namespace glint {

struct RayCounts {
  uint64_t closest = 0;  // queries for the nearest hit: camera, reflected, refracted, photon rays
  uint64_t shadow = 0;   // queries for what lies between a point and a light
  uint64_t total() const { return closest + shadow; }
  RayCounts operator-(const RayCounts& earlier) const { return {closest - earlier.closest, shadow - earlier.shadow}; }
};

// The counts of every thread so far.
RayCounts ray_counts();

namespace detail {
struct ThreadRayCounts {
  std::atomic<uint64_t> closest{0}, shadow{0};  // written by their thread only, read by any
};
ThreadRayCounts& this_thread_ray_counts();
inline void bump(std::atomic<uint64_t>& n) { n.store(n.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed); }
}  // namespace detail

inline void count_closest_ray() { detail::bump(detail::this_thread_ray_counts().closest); }
inline void count_shadow_ray() { detail::bump(detail::this_thread_ray_counts().shadow); }

}  // namespace glint
