#include "engine/core/portable_math.hpp"

#include <cmath>
#include <limits>

namespace sks {

namespace {

constexpr double factorial(int n) {
  double f = 1.0;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

// atan on [0, 1]: two half-angle steps bring the argument under tan(pi/16) ~ 0.199, where the
// Taylor series to z^23 is exact to well below double precision.
double atan_unit(double z) {
  for (int i = 0; i < 2; ++i) z = z / (1.0 + std::sqrt(1.0 + z * z));
  const double z2 = z * z;
  double sum = 0.0;
  for (int n = 23; n >= 3; n -= 2) sum = z2 * (((n - 1) / 2 % 2 == 0 ? 1.0 : -1.0) / n + sum);
  return 4.0 * (z + z * sum);
}

// sin and cos on [-pi/4, pi/4]: Taylor series to x^19 and x^18, below half an ulp there.
double sin_reduced(double x) {
  const double x2 = x * x;
  double sum = 0.0;
  for (int n = 19; n >= 3; n -= 2) sum = x2 * ((((n - 1) / 2) % 2 == 0 ? 1.0 : -1.0) / factorial(n) + sum);
  return x + x * sum;
}

double cos_reduced(double x) {
  const double x2 = x * x;
  double sum = 0.0;
  for (int n = 18; n >= 2; n -= 2) sum = x2 * (((n / 2) % 2 == 0 ? 1.0 : -1.0) / factorial(n) + sum);
  return 1.0 + sum;
}

// x = k pi/2 + r with |r| <= pi/4 (Cody and Waite, pi/2 split so that k * pio2_hi is exact for
// |k| < 2^20). Returns r and k mod 4.
double reduce_quarter_turns(double x, int& quadrant) {
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_hi = 1.57079632673412561417e+00;
  constexpr double pio2_lo = 6.07710050650619224932e-11;
  const double k = std::nearbyint(x * two_over_pi);
  quadrant = static_cast<int>(std::fmod(k, 4.0));
  if (quadrant < 0) quadrant += 4;
  return (x - k * pio2_hi) - k * pio2_lo;
}

}  // namespace

double portable_sin(double x) {
  if (!std::isfinite(x)) return std::numeric_limits<double>::quiet_NaN();
  int quadrant = 0;
  const double r = reduce_quarter_turns(x, quadrant);
  switch (quadrant) {
    case 0: return sin_reduced(r);
    case 1: return cos_reduced(r);
    case 2: return -sin_reduced(r);
    default: return -cos_reduced(r);
  }
}

double portable_cos(double x) {
  if (!std::isfinite(x)) return std::numeric_limits<double>::quiet_NaN();
  int quadrant = 0;
  const double r = reduce_quarter_turns(x, quadrant);
  switch (quadrant) {
    case 0: return cos_reduced(r);
    case 1: return -sin_reduced(r);
    case 2: return -cos_reduced(r);
    default: return sin_reduced(r);
  }
}

double portable_atan2(double y, double x) {
  const double ay = std::fabs(y);
  const double ax = std::fabs(x);
  if (ay == 0.0 && ax == 0.0) return 0.0;
  double r = ay <= ax ? atan_unit(ay / ax) : pi / 2.0 - atan_unit(ax / ay);
  if (x < 0.0) r = pi - r;
  return y < 0.0 ? -r : r;
}

double portable_exp(double x) {
  if (x != x) return x;
  if (x < -745.0) return 0.0;
  if (x > 709.78) return std::numeric_limits<double>::infinity();
  // Cody and Waite: x = n ln2 + r with |r| <= ln2 / 2, ln2 split so that n * ln2_hi is exact.
  constexpr double ln2_hi = 6.93147180369123816490e-01;
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr double inv_ln2 = 1.44269504088896338700e+00;
  const double n = std::floor(x * inv_ln2 + 0.5);
  const double r = (x - n * ln2_hi) - n * ln2_lo;
  double term = 1.0;
  double sum = 1.0;
  for (int i = 1; i <= 14; ++i) {
    term = term * r / i;
    sum += term;
  }
  return std::ldexp(sum, static_cast<int>(n));
}

}  // namespace sks
