// Render progress: on a terminal one line redrawn in place; elsewhere (a log, a farm worker) a
// plain line at each tenth of the image, at most one every few seconds, so a log shows a long
// render moving without filling up (a render of a few seconds adds none).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

namespace glint::cli {

using Clock = std::chrono::steady_clock;

class Progress {
 public:
  enum class Mode { Off, Terminal, Lines };

  // `samples`: how many camera samples the whole render takes, for the rate.
  Progress(std::string label, Mode mode, double samples)
      : label_(std::move(label)), mode_(mode), samples_(samples), start_(Clock::now()), last_(start_) {
    // GLINT_PROGRESS_SECONDS sets the least time between plain lines (default 5; tests use 0).
    if (const char* s = std::getenv("GLINT_PROGRESS_SECONDS")) line_gap_ = std::max(0.0, std::atof(s));
  }

  void update(double fraction) {
    if (mode_ == Mode::Off) return;
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    const double since_last = std::chrono::duration<double>(now - last_).count();
    const int tenth = int(fraction * 10 + 1e-9);
    // A plain line at 100% would only repeat the line that reports the finished image.
    if (mode_ == Mode::Terminal ? since_last < 0.2 && fraction < 1
                                : tenth <= last_tenth_ || since_last < line_gap_ || fraction >= 1)
      return;
    last_ = now;
    last_tenth_ = tenth;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    const double rate = elapsed > 0 ? samples_ * fraction / elapsed : 0;
    if (mode_ == Mode::Terminal)
      std::fprintf(stderr, "\r  %s %3d%%  %s samples/s  ETA %.1fs   ", label_.c_str(), int(fraction * 100),
                   human(rate).c_str(), eta);
    else
      std::fprintf(stderr, "glint: %s: %d%%, %s samples/s, ETA %.1fs\n", label_.c_str(), int(fraction * 100),
                   human(rate).c_str(), eta);
    std::fflush(stderr);
  }

  void finish() {
    if (mode_ == Mode::Terminal) std::fprintf(stderr, "\r\033[K");
  }

 private:
  static std::string human(double v) {
    char text[32];
    if (v >= 1e6) std::snprintf(text, sizeof text, "%.2fM", v / 1e6);
    else if (v >= 1e3) std::snprintf(text, sizeof text, "%.1fk", v / 1e3);
    else std::snprintf(text, sizeof text, "%.0f", v);
    return text;
  }

  std::string label_;
  Mode mode_;
  double samples_;
  double line_gap_ = 5;
  int last_tenth_ = 0;
  Clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace glint::cli
