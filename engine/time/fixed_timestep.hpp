#pragma once
// Fiedler's fixed timestep: real time accumulates, whole ticks of fixed length are run, and the
// remainder gives the display an interpolation factor between the last two ticks.
//
// Catch-up is bounded by time, never by a count of ticks: a frame that took 250 ms has 15 ticks
// due, and all 15 run, so a session keeps 60 ticks per wall-clock second at 4 frames a second.
// Time is dropped only when the simulation cannot catch up: when it is more than `max_lag_seconds`
// behind (a debugger stop, a suspended laptop, or ticks that cost more than their length, whose
// lag grows until it reaches the bound). The loop also stops a frame's catch-up once its ticks
// have used `max_catch_up_seconds` of wall time, so the window still draws; what is left stays due.
// The simulation never sees this class: it sees tick numbers.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sks {

struct CatchUpLimits {
  double max_lag_seconds = 1.0;       // more behind than this is dropped
  double max_catch_up_seconds = 0.25; // of wall time spent on ticks in one frame
};

class FixedTimestep {
 public:
  explicit FixedTimestep(std::uint32_t tick_rate = 60, CatchUpLimits limits = {})
      : tick_seconds_(1.0 / static_cast<double>(tick_rate == 0 ? 1 : tick_rate)), limits_(limits) {}

  // Adds `elapsed_seconds` of real time (scaled by `speed`); time beyond the lag bound is dropped.
  void add(double elapsed_seconds, double speed = 1.0) {
    if (!(elapsed_seconds > 0.0) || !(speed > 0.0)) return;
    accumulator_ += elapsed_seconds * speed;
    const double bound = std::max(limits_.max_lag_seconds * speed, tick_seconds_);
    if (accumulator_ > bound) {
      const double excess_ticks = std::floor((accumulator_ - bound) / tick_seconds_);
      dropped_seconds_ += excess_ticks * tick_seconds_;
      accumulator_ -= excess_ticks * tick_seconds_;
    }
  }

  // Takes one due tick, if there is one.
  bool take_tick() {
    if (accumulator_ < tick_seconds_) return false;
    accumulator_ -= tick_seconds_;
    return true;
  }

  std::uint32_t ticks_due() const { return static_cast<std::uint32_t>(std::floor(accumulator_ / tick_seconds_)); }

  // add() and every due tick taken: how many to run now, for callers that run them all.
  std::uint32_t advance(double elapsed_seconds, double speed = 1.0) {
    add(elapsed_seconds, speed);
    std::uint32_t ticks = 0;
    while (take_tick()) ++ticks;
    return ticks;
  }

  // How far the display is between the last tick and the next one, in [0, 1) once the due ticks
  // are taken.
  double interpolation() const { return std::min(accumulator_ / tick_seconds_, 1.0); }
  // Real time not yet simulated: the due ticks and the part of a tick after them.
  double behind_seconds() const { return accumulator_; }
  double tick_seconds() const { return tick_seconds_; }
  double dropped_seconds() const { return dropped_seconds_; }
  const CatchUpLimits& limits() const { return limits_; }

 private:
  double tick_seconds_;
  CatchUpLimits limits_;
  double accumulator_ = 0.0;
  double dropped_seconds_ = 0.0;
};

}  // namespace sks
