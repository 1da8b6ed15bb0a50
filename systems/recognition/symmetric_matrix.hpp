#pragma once
// Dense symmetric positive definite matrices, small enough (13 x 13 for Rubine's features) that a
// Cholesky inverse is the simplest exact tool.

#include <cstddef>
#include <optional>
#include <vector>

namespace sks::recognition {

// Row-major n x n.
struct SquareMatrix {
  std::size_t n = 0;
  std::vector<double> values;

  explicit SquareMatrix(std::size_t size = 0) : n(size), values(size * size, 0.0) {}
  double& at(std::size_t row, std::size_t col) { return values[row * n + col]; }
  double at(std::size_t row, std::size_t col) const { return values[row * n + col]; }
};

// The inverse of a symmetric positive definite matrix; nullopt when it is not positive definite.
std::optional<SquareMatrix> invert_positive_definite(const SquareMatrix& m);

}  // namespace sks::recognition
