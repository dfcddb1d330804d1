// A one-line progress display with an ETA, on a terminal only.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace glint::cli {

using Clock = std::chrono::steady_clock;

class Progress {
 public:
  Progress(std::string label, bool enabled)
      : label_(std::move(label)), enabled_(enabled), start_(Clock::now()) {}
  void update(double fraction) {
    if (!enabled_) return;
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(200) && fraction < 1) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r  %s %3d%%  ETA %.1fs   ", label_.c_str(), int(fraction * 100), eta);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\r\033[K");
  }

 private:
  std::string label_;
  bool enabled_;
  Clock::time_point start_, last_;
  std::mutex mutex_;
};

// What one render command covers of each scene's image: a tile of rows, a range of samples.
}  // namespace glint::cli
