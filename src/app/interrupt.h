// What stops a render at the next tile, so that what is done can be saved and resumed: Ctrl-C
// (SIGINT) or SIGTERM, or a time limit. A second signal ends the process at once, as it would
// without this (pending temporaries removed).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <optional>
#include <thread>

namespace glint::cli {

class StopOnSignal {
 public:
  StopOnSignal();  // while it lives; one at a time
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const std::atomic<bool>& requested() const;
  int signal_number() const;  // the signal that asked, 0 if none
  static const char* name(int signal);  // "SIGINT"

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

// One render's stop flag (RenderOptions::cancel): raised when a signal asks or `seconds` have
// passed since it was made, by a thread of its own that looks every 10 ms, so that neither a
// signal nor the clock waits for a tile to finish before the render learns of it.
class RenderWatch {
 public:
  RenderWatch(const StopOnSignal& signals, std::optional<int> seconds);
  RenderWatch(const RenderWatch&) = delete;
  RenderWatch& operator=(const RenderWatch&) = delete;

  const std::atomic<bool>& cancel() const { return cancel_; }
  bool timed_out() const { return timed_out_.load(); }

 private:
  std::atomic<bool> cancel_{false}, timed_out_{false};
  std::mutex mutex_;
  std::condition_variable_any wake_;
  std::jthread thread_;
};

}  // namespace glint::cli
