#include "systems/contour/scalis_edge.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sks::contour {
namespace {

FieldSample at(const EdgeGeometry& e, glm::dvec2 p) {
  FieldSample s;
  accumulate_edge(e, p, s);
  return s;
}

// Reference: the same integral by composite Simpson with very many pieces.
double reference_value(const EdgeGeometry& e, glm::dvec2 p) {
  const int n = 200000;
  const glm::dvec2 ab = e.b - e.a;
  const double length = std::sqrt(ab.x * ab.x + ab.y * ab.y);
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = length * i / n;
    const double s = e.weight_a + (e.weight_b - e.weight_a) * t / length;
    const glm::dvec2 c = e.a + ab * (t / length);
    const double r2 = (p.x - c.x) * (p.x - c.x) + (p.y - c.y) * (p.y - c.y);
    const double q = std::max(0.0, 1.0 - r2 / (4.0 * s * s));
    const double f = q * q * q / s;
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  return field_normalisation * sum * (length / n) / 3.0;
}

TEST(ScalisEdge, AStraightEdgesIsoLineLiesAtItsWeight) {
  for (const double sigma : {2.0, 20.0, 200.0}) {
    const EdgeGeometry e{{0.0, 0.0}, {20.0 * sigma, 0.0}, sigma, sigma};
    EXPECT_NEAR(at(e, {10.0 * sigma, sigma}).value, 1.0, 1e-6) << "sigma " << sigma;
    EXPECT_NEAR(at(e, {10.0 * sigma, -sigma}).value, 1.0, 1e-6);
    EXPECT_NEAR(at(e, {10.0 * sigma, 2.0 * sigma}).value, 0.0, 1e-12) << "compact: nothing beyond 2 sigma";
  }
}

TEST(ScalisEdge, TheFieldIsScaleInvariant) {
  const EdgeGeometry small{{0.0, 0.0}, {30.0, 10.0}, 5.0, 8.0};
  const EdgeGeometry big{{0.0, 0.0}, {300.0, 100.0}, 50.0, 80.0};
  for (const glm::dvec2 p : {glm::dvec2(5, 4), glm::dvec2(20, -3), glm::dvec2(33, 12), glm::dvec2(-4, 1)})
    EXPECT_NEAR(at(small, p).value, at(big, p * 10.0).value, 1e-9);
}

TEST(ScalisEdge, MatchesAFineQuadratureOnTaperedEdges) {
  const EdgeGeometry mild{{0.0, 0.0}, {100.0, 0.0}, 18.0, 22.0};
  const EdgeGeometry steep{{0.0, 0.0}, {100.0, 40.0}, 6.0, 40.0};
  for (const EdgeGeometry& e : {mild, steep})
    for (const glm::dvec2 p : {glm::dvec2(50, 10), glm::dvec2(10, 8), glm::dvec2(95, 30), glm::dvec2(60, 50)}) {
      const double reference = reference_value(e, p);
      EXPECT_NEAR(at(e, p).value, reference, 2e-4 * std::max(reference, 0.25)) << p.x << "," << p.y;
    }
}

TEST(ScalisEdge, TheGradientIsTheFieldsDerivative) {
  const EdgeGeometry e{{10.0, 20.0}, {110.0, 60.0}, 12.0, 25.0};
  for (const glm::dvec2 p : {glm::dvec2(50, 30), glm::dvec2(100, 70), glm::dvec2(20, 40)}) {
    const double h = 1e-4;
    const double dx = (at(e, p + glm::dvec2(h, 0)).value - at(e, p - glm::dvec2(h, 0)).value) / (2 * h);
    const double dy = (at(e, p + glm::dvec2(0, h)).value - at(e, p - glm::dvec2(0, h)).value) / (2 * h);
    const FieldSample s = at(e, p);
    EXPECT_NEAR(s.gradient.x, dx, 1e-6);
    EXPECT_NEAR(s.gradient.y, dy, 1e-6);
  }
}

TEST(ScalisEdge, DegenerateEdgesContributeNothing) {
  EXPECT_EQ(at({{5, 5}, {5, 5}, 10, 10}, {5, 5}).value, 0.0);
  EXPECT_GT(at({{0, 0}, {10, 0}, 0.0, 0.0}, {5, 0}).value, 0.0) << "zero weights are clamped, not divided by";
}

}  // namespace
}  // namespace sks::contour
