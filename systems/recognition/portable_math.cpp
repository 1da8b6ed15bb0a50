#include "systems/recognition/portable_math.hpp"

#include <cmath>
#include <limits>

namespace sks::recognition {

namespace {

// atan on [0, 1]: two half-angle steps bring the argument under tan(pi/16) ~ 0.199, where the
// Taylor series to z^23 is exact to well below double precision.
double atan_unit(double z) {
  for (int i = 0; i < 2; ++i) z = z / (1.0 + std::sqrt(1.0 + z * z));
  const double z2 = z * z;
  double sum = 0.0;
  for (int n = 23; n >= 3; n -= 2) sum = z2 * (((n - 1) / 2 % 2 == 0 ? 1.0 : -1.0) / n + sum);
  return 4.0 * (z + z * sum);
}

}  // namespace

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

}  // namespace sks::recognition
