#include "interrupt.h"

#include <stdexcept>

namespace glint::cli {
namespace {

std::atomic<bool> stop{false};
std::atomic<int> stop_signal{0};
struct sigaction* previous[2] = {nullptr, nullptr};  // SIGINT's, SIGTERM's

void on_signal(int sig) {
  int none = 0;
  if (stop_signal.compare_exchange_strong(none, sig)) {
    stop.store(true);
    return;
  }
  // Asked twice: the handler that was there before (it removes temporaries and re-raises).
  sigaction(sig, previous[sig == SIGINT ? 0 : 1], nullptr);
  raise(sig);
}

}  // namespace

StopOnSignal::StopOnSignal() {
  if (previous[0]) throw std::logic_error("StopOnSignal: one at a time");
  stop.store(false);
  stop_signal.store(0);
  previous[0] = &previous_int_;
  previous[1] = &previous_term_;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &previous_int_);
  sigaction(SIGTERM, &sa, &previous_term_);
}

StopOnSignal::~StopOnSignal() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
  previous[0] = previous[1] = nullptr;
}

const std::atomic<bool>& StopOnSignal::requested() const { return stop; }

int StopOnSignal::signal_number() const { return stop_signal.load(); }
const char* StopOnSignal::name(int signal) { return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal"; }

RenderWatch::RenderWatch(const StopOnSignal& signals, std::optional<int> seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds.value_or(0));
  thread_ = std::jthread([this, &signals, seconds, deadline](std::stop_token done) {
    std::unique_lock lock(mutex_);
    while (!done.stop_requested()) {
      if (signals.requested()) {
        cancel_.store(true);
        return;
      }
      if (seconds && std::chrono::steady_clock::now() >= deadline) {
        timed_out_.store(true);
        cancel_.store(true);
        return;
      }
      wake_.wait_for(lock, done, std::chrono::milliseconds(10), [] { return false; });
    }
  });
}

}  // namespace glint::cli
