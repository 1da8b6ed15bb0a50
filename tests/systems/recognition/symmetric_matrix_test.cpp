#include "systems/recognition/symmetric_matrix.hpp"

#include <gtest/gtest.h>

namespace sks::recognition {
namespace {

TEST(SymmetricMatrix, InverseTimesMatrixIsTheIdentity) {
  SquareMatrix m(3);
  const double values[9] = {4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 2};
  for (std::size_t i = 0; i < 9; ++i) m.values[i] = values[i];
  const auto inverse = invert_positive_definite(m);
  ASSERT_TRUE(inverse);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      double s = 0.0;
      for (std::size_t k = 0; k < 3; ++k) s += m.at(i, k) * inverse->at(k, j);
      EXPECT_NEAR(s, i == j ? 1.0 : 0.0, 1e-14);
    }
}

TEST(SymmetricMatrix, RefusesASingularMatrix) {
  SquareMatrix m(2);
  m.values = {1, 2, 2, 4};
  EXPECT_FALSE(invert_positive_definite(m));
}

}  // namespace
}  // namespace sks::recognition
