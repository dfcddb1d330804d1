// Render progress: on a terminal one line redrawn in place; elsewhere (a log, a farm worker) a
// plain line at each tenth of the image, at most one every few seconds, so a log shows a long
// render moving without filling up (a render of a few seconds adds none). A log file gets the
// plain lines either way.
#pragma once

#include "log.h"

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
      : label_(std::move(label)), mode_(mode), samples_(samples), start_(Clock::now()), last_draw_(start_),
        last_line_(start_) {
    // GLINT_PROGRESS_SECONDS sets the least time between plain lines (default 5; tests use 0).
    if (const char* s = std::getenv("GLINT_PROGRESS_SECONDS")) line_gap_ = std::max(0.0, std::atof(s));
  }

  void update(double fraction) {
    if (mode_ == Mode::Off) return;
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    const int tenth = int(fraction * 10 + 1e-9);
    const bool redraw = mode_ == Mode::Terminal && (seconds(last_draw_, now) >= 0.2 || fraction >= 1);
    // A plain line at 100% would only repeat the line that reports the finished image. On a
    // terminal the plain lines go to the log file alone, if there is one.
    const bool line = (mode_ == Mode::Lines || log_file_open()) && tenth > last_tenth_ &&
                      seconds(last_line_, now) >= line_gap_ && fraction < 1;
    if (!redraw && !line) return;
    const double elapsed = seconds(start_, now);
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    const double rate = elapsed > 0 ? samples_ * fraction / elapsed : 0;
    if (redraw) {
      last_draw_ = now;
      std::fprintf(stderr, "\r  %s %3d%%  %s samples/s  ETA %.1fs   ", label_.c_str(), int(fraction * 100),
                   human(rate).c_str(), eta);
      std::fflush(stderr);
    }
    if (line) {
      last_line_ = now;
      last_tenth_ = tenth;
      char text[64];
      std::snprintf(text, sizeof text, "%d%%, %s samples/s, ETA %.1fs", int(fraction * 100), human(rate).c_str(), eta);
      const std::string message = "glint: " + label_ + ": " + text;
      if (mode_ == Mode::Lines) log_info(message);
      else log_file_only(message);
    }
  }

  void finish() {
    if (mode_ == Mode::Terminal) std::fprintf(stderr, "\r\033[K");
  }

 private:
  static double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }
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
  Clock::time_point start_, last_draw_, last_line_;
  std::mutex mutex_;
};

}  // namespace glint::cli
