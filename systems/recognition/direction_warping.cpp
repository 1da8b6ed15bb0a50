#include "systems/recognition/direction_warping.hpp"

#include <array>
#include <limits>
#include <utility>

namespace sks::recognition {

namespace {

constexpr std::size_t steps = template_points - 1;
constexpr std::size_t width = 2 * warping_band + 1;
constexpr double unreachable = std::numeric_limits<double>::infinity();

// By value, so that the compiler emits minsd: std::min's references made it branch, and those
// branches mispredict on every other cell.
double least(double a, double b) { return a < b ? a : b; }

}  // namespace

Rotation best_rotation(const RotationFit& positions) {
  const double s = similarity_any_rotation(positions);
  if (s <= 0.0) return {};
  return {positions.a / s, positions.b / s};
}

double direction_warping(const StepVector& stored, const StepVector& candidate, Rotation rotation, double give_up_above) {
  const double limit = give_up_above * static_cast<double>(steps);
  // Two rows of the table, each only its band wide: slot s + 1 of row i is cell (i, i + s - band),
  // with an unreachable guard at each end; cell (i - 1, c) is one slot to the right in the row above.
  std::array<double, width + 2> rows[2];
  rows[0].fill(unreachable);
  rows[1].fill(unreachable);
  double* above = rows[0].data();
  double* current = rows[1].data();
  above[warping_band + 1] = 0.0;  // cell (-1, -1): the empty prefix
  for (std::size_t i = 0; i < steps; ++i) {
    // Stored step i turned by the rotation: its dot product with a candidate step is their cosine.
    const double ax = rotation.cos * stored[2 * i] - rotation.sin * stored[2 * i + 1];
    const double ay = rotation.cos * stored[2 * i + 1] + rotation.sin * stored[2 * i];
    const std::size_t first = i < warping_band ? warping_band - i : 0;
    const std::size_t last = steps + warping_band - i < width ? steps + warping_band - i : width;  // one past
    double row_least = unreachable;
    double left = unreachable;
    for (std::size_t s = first; s < last; ++s) {
      const std::size_t j = i + s - warping_band;
      const double cost = 1.0 - (ax * candidate[2 * j] + ay * candidate[2 * j + 1]);
      left = cost + least(least(above[s + 1], above[s + 2]), left);
      current[s + 1] = left;
      row_least = least(row_least, left);
    }
    if (row_least > limit) return give_up_above + 1.0;
    for (std::size_t s = 0; s < first; ++s) current[s + 1] = unreachable;
    for (std::size_t s = last; s < width; ++s) current[s + 1] = unreachable;
    std::swap(above, current);
  }
  return above[warping_band + 1] / static_cast<double>(steps);
}

}  // namespace sks::recognition
