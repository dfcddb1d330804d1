// Ctrl-C (SIGINT) or SIGTERM during a render: the first asks the render to stop at the next tile,
// so that what is done can be saved and resumed; a second ends the process at once, as it would
// without this (pending temporaries removed).
#pragma once

#include <atomic>
#include <csignal>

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

}  // namespace glint::cli
