#include "systems/recognition/symmetric_matrix.hpp"

#include <cmath>

namespace sks::recognition {

std::optional<SquareMatrix> invert_positive_definite(const SquareMatrix& m) {
  const std::size_t n = m.n;
  SquareMatrix l(n);
  for (std::size_t j = 0; j < n; ++j) {
    double d = m.at(j, j);
    for (std::size_t k = 0; k < j; ++k) d -= l.at(j, k) * l.at(j, k);
    if (!(d > 0.0)) return std::nullopt;
    l.at(j, j) = std::sqrt(d);
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = m.at(i, j);
      for (std::size_t k = 0; k < j; ++k) s -= l.at(i, k) * l.at(j, k);
      l.at(i, j) = s / l.at(j, j);
    }
  }
  // L^-1 column by column (forward substitution), then A^-1 = L^-T L^-1.
  SquareMatrix inv_l(n);
  for (std::size_t c = 0; c < n; ++c) {
    for (std::size_t i = c; i < n; ++i) {
      double s = i == c ? 1.0 : 0.0;
      for (std::size_t k = c; k < i; ++k) s -= l.at(i, k) * inv_l.at(k, c);
      inv_l.at(i, c) = s / l.at(i, i);
    }
  }
  SquareMatrix inverse(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j <= i; ++j) {
      double s = 0.0;
      for (std::size_t k = i; k < n; ++k) s += inv_l.at(k, i) * inv_l.at(k, j);
      inverse.at(i, j) = s;
      inverse.at(j, i) = s;
    }
  return inverse;
}

}  // namespace sks::recognition
