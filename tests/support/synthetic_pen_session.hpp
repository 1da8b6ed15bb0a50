#pragma once
// A synthetic pen session for tests and benchmarks: no GoogleTest here, so benchmarks can use it.

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/core/prng.hpp"
#include "engine/input/event.hpp"

namespace sks::test {

// Pen samples at `reports_per_second` over `ticks` ticks of 60 Hz: strokes of ~2 s with 0.5 s
// pauses, smooth motion with sensor noise, varying pressure and tilt, jittered timestamps.
inline std::vector<std::vector<input::InputEvent>> synthetic_pen_session(std::uint32_t ticks, double reports_per_second) {
  std::vector<std::vector<input::InputEvent>> per_tick(ticks);
  Prng prng(2024);
  const double period_us = 1e6 / reports_per_second;
  const double session_us = ticks * (1e6 / 60.0);
  bool touching = false;
  for (double t = 0.0; t < session_us; t += period_us) {
    const double phase = std::fmod(t, 2.5e6);
    const bool want_touch = phase < 2.0e6;
    input::InputEvent e;
    e.kind = want_touch ? (touching ? input::EventKind::pen_move : input::EventKind::pen_down)
                        : (touching ? input::EventKind::pen_up : input::EventKind::pen_hover);
    touching = want_touch;
    const double s = t * 1e-6;
    e.x = static_cast<std::int32_t>((640.0 + 300.0 * std::sin(s * 0.7) + 40.0 * std::sin(s * 5.3)) * 256.0) +
          static_cast<std::int32_t>(prng.next_below(64)) - 32;
    e.y = static_cast<std::int32_t>((360.0 + 200.0 * std::cos(s * 0.9) + 30.0 * std::sin(s * 4.1)) * 256.0) +
          static_cast<std::int32_t>(prng.next_below(64)) - 32;
    e.pressure = want_touch ? static_cast<std::uint16_t>(30000 + 20000 * std::sin(s * 3.0) + prng.next_below(200)) : 0;
    e.tilt_x = static_cast<std::int16_t>(1500 + 300 * std::sin(s));
    e.tilt_y = static_cast<std::int16_t>(-800 + 200 * std::cos(s));
    e.pen_flags = static_cast<std::uint8_t>(input::pen_flag::in_range | (want_touch ? input::pen_flag::tip : 0));
    e.time_us = static_cast<std::uint64_t>(t) + prng.next_below(150);
    const auto tick = static_cast<std::uint32_t>(t / (1e6 / 60.0));
    e.tick = tick;
    per_tick[tick].push_back(e);
  }
  return per_tick;
}

}  // namespace sks::test
