#include "engine/hid/pressure_curve.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sks::hid {

void check_pressure_settings(const PressureSettings& s) {
  if (!(s.softness >= -1.0 && s.softness <= 1.0))
    throw std::runtime_error("pressure softness " + std::to_string(s.softness) + ": must be -1 to 1");
  if (!(s.release >= 0.0 && s.release < s.press && s.press < 1.0))
    throw std::runtime_error("pressure thresholds " + std::to_string(s.press) + " and " + std::to_string(s.release) +
                             ": need 0 <= release < press < 1");
}

double pressure_curve(double p, double softness) {
  if (!(p > 0.0)) return 0.0;
  if (p >= 1.0) return 1.0;
  const double a = 0.5 * (1.0 - softness);  // control point x
  const double b = 0.5 * (1.0 + softness);  // control point y
  // x(t) = 2t(1-t)a + t^2 solved for t, in the form that needs no special case at s = 0.
  const double t = p / (a + std::sqrt(a * a + softness * p));
  const double y = 2.0 * t * (1.0 - t) * b + t * t;
  return y < 0.0 ? 0.0 : (y > 1.0 ? 1.0 : y);
}

double TipThreshold::stroke_pressure(double pressure) const {
  return pressure_curve((pressure - settings_.release) / (1.0 - settings_.release), settings_.softness);
}

}  // namespace sks::hid
