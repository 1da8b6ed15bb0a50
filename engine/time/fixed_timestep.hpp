#pragma once
// Fiedler's fixed timestep: real time accumulates, whole ticks of fixed length are run, and the
// remainder gives the display an interpolation factor between the last two ticks. Catch-up is
// capped so a stall (a debugger, a swapped-out window) cannot start a spiral of death: the
// excess is dropped, which slows the session down but never changes what a tick computes.
// The simulation never sees this class: it sees tick numbers.

#include <cmath>
#include <cstdint>

namespace sks {

class FixedTimestep {
 public:
  explicit FixedTimestep(std::uint32_t tick_rate = 60, std::uint32_t max_catch_up_ticks = 8)
      : tick_seconds_(1.0 / static_cast<double>(tick_rate == 0 ? 1 : tick_rate)),
        max_catch_up_ticks_(max_catch_up_ticks == 0 ? 1 : max_catch_up_ticks) {}

  // Adds `elapsed_seconds` of real time (scaled by `speed`) and returns how many ticks to run now.
  std::uint32_t advance(double elapsed_seconds, double speed = 1.0) {
    if (!(elapsed_seconds > 0.0) || !(speed > 0.0)) return 0;
    accumulator_ += elapsed_seconds * speed;
    std::uint32_t ticks = 0;
    while (accumulator_ >= tick_seconds_ && ticks < max_catch_up_ticks_) {
      accumulator_ -= tick_seconds_;
      ++ticks;
    }
    if (accumulator_ >= tick_seconds_) {
      const double whole_ticks_behind = std::floor(accumulator_ / tick_seconds_);
      dropped_seconds_ += whole_ticks_behind * tick_seconds_;
      accumulator_ -= whole_ticks_behind * tick_seconds_;
    }
    return ticks;
  }

  // How far the display is between the last tick and the next one, in [0, 1).
  double interpolation() const { return accumulator_ / tick_seconds_; }
  double tick_seconds() const { return tick_seconds_; }
  double dropped_seconds() const { return dropped_seconds_; }
  std::uint32_t max_catch_up_ticks() const { return max_catch_up_ticks_; }

 private:
  double tick_seconds_;
  std::uint32_t max_catch_up_ticks_;
  double accumulator_ = 0.0;
  double dropped_seconds_ = 0.0;
};

}  // namespace sks
