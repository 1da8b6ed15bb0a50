#pragma once
// Live values (doubles from GLFW or a tablet) become the integers of InputEvent here and only here,
// before anything is recorded or simulated: the live session runs on exactly what a replay will
// see (Doom's write-then-read-back). The dequantize functions are exact in float.

#include <cmath>
#include <cstdint>
#include <limits>

namespace sks::input {

inline constexpr double position_scale = 256.0;
inline constexpr double pressure_scale = 65535.0;
inline constexpr double tilt_scale = 100.0;

namespace detail {
template <class Int>
Int round_clamped(double value) {
  if (!(value == value)) return 0;  // NaN from a broken device becomes zero, never UB
  const double lo = static_cast<double>(std::numeric_limits<Int>::min());
  const double hi = static_cast<double>(std::numeric_limits<Int>::max());
  const double r = std::nearbyint(value);
  return static_cast<Int>(r < lo ? lo : (r > hi ? hi : r));
}
}  // namespace detail

inline std::int32_t quantize_position(double pixels) { return detail::round_clamped<std::int32_t>(pixels * position_scale); }
inline std::uint16_t quantize_pressure(double unit) {
  const double clamped = unit < 0.0 ? 0.0 : (unit > 1.0 ? 1.0 : unit);
  return detail::round_clamped<std::uint16_t>(clamped * pressure_scale);
}
inline std::int16_t quantize_tilt(double degrees) {
  const double clamped = degrees < -90.0 ? -90.0 : (degrees > 90.0 ? 90.0 : degrees);
  return detail::round_clamped<std::int16_t>(clamped * tilt_scale);
}
inline std::int32_t quantize_scroll(double steps) { return detail::round_clamped<std::int32_t>(steps * position_scale); }

inline float position_pixels(std::int32_t q) { return static_cast<float>(q) / 256.0f; }
inline float pressure_unit(std::uint16_t q) { return static_cast<float>(q) / 65535.0f; }
inline float tilt_degrees(std::int16_t q) { return static_cast<float>(q) / 100.0f; }

}  // namespace sks::input
