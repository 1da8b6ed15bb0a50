#include "systems/building/polygon_triangulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sks::building {
namespace {

using Loop = std::vector<glm::dvec2>;

// The triangles' areas, each signed as the outer loop winds: all positive when they are wound alike.
struct Covered {
  double area = 0.0;
  double most_negative = 0.0;
};

Covered covered(const std::vector<std::uint32_t>& triangles, const Loop& outer, const std::vector<Loop>& holes) {
  Loop all = outer;
  for (const Loop& h : holes) all.insert(all.end(), h.begin(), h.end());
  const double sign = signed_area(outer) < 0.0 ? -1.0 : 1.0;
  Covered c;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const double a = sign * signed_area({all[triangles[t]], all[triangles[t + 1]], all[triangles[t + 2]]});
    c.area += a;
    c.most_negative = std::min(c.most_negative, a);
  }
  return c;
}

TEST(PolygonTriangulation, ASquareIsTwoTriangles) {
  const Loop square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto t = triangulate(square, {});
  EXPECT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(covered(t, square, {}).area, 1.0);
}

TEST(PolygonTriangulation, AConcaveLShapeIsCoveredOnceWoundAlike) {
  const Loop l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  for (const bool reversed : {false, true}) {
    Loop loop = l;
    if (reversed) std::reverse(loop.begin(), loop.end());
    const auto t = triangulate(loop, {});
    const Covered c = covered(t, loop, {});
    EXPECT_NEAR(c.area, 5.0, 1e-12) << "reversed " << reversed;
    EXPECT_GE(c.most_negative, 0.0);
  }
}

TEST(PolygonTriangulation, AHoleIsLeftOpen) {
  const Loop outer = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Loop hole = {{3, 3}, {3, 6}, {6, 6}, {6, 3}};  // the other way round
  const auto t = triangulate(outer, {hole});
  const Covered c = covered(t, outer, {hole});
  EXPECT_NEAR(c.area, 100.0 - 9.0, 1e-9);
  EXPECT_GE(c.most_negative, 0.0);
}

TEST(PolygonTriangulation, ADenseWavyOutlineWithTwoHoles) {
  Loop outer;
  for (int i = 0; i < 720; ++i) {
    const double a = 2.0 * M_PI * i / 720.0;
    const double r = 100.0 + 15.0 * std::sin(7.0 * a);
    outer.push_back({r * std::cos(a), r * std::sin(a)});
  }
  auto circle = [](glm::dvec2 c, double r) {
    Loop loop;
    for (int i = 0; i < 90; ++i) {
      const double a = -2.0 * M_PI * i / 90.0;  // clockwise: a hole
      loop.push_back(c + r * glm::dvec2(std::cos(a), std::sin(a)));
    }
    return loop;
  };
  const std::vector<Loop> holes = {circle({-40, 0}, 20), circle({40, 10}, 25)};
  double expected = signed_area(outer);
  for (const Loop& h : holes) expected += signed_area(h);
  const Covered c = covered(triangulate(outer, holes), outer, holes);
  EXPECT_NEAR(c.area, expected, 1e-6 * expected);
  EXPECT_GE(c.most_negative, -1e-9);
}

TEST(PolygonTriangulation, TooFewPointsGiveNothing) { EXPECT_TRUE(triangulate({{0, 0}, {1, 1}}, {}).empty()); }

}  // namespace
}  // namespace sks::building
