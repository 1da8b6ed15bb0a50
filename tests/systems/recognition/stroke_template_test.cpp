#include "systems/recognition/stroke_template.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::recognition {
namespace {

using test::polyline;

StrokePoints rotated(const StrokePoints& s, double angle) {
  StrokePoints out = s;
  for (StrokePoint& p : out) {
    const double x = p.x, y = p.y;
    p.x = x * std::cos(angle) - y * std::sin(angle);
    p.y = x * std::sin(angle) + y * std::cos(angle);
  }
  return out;
}

TEST(StrokeTemplate, ResamplesToEquallySpacedPoints) {
  const StrokePoints r = resample({{0, 0, 0}, {10, 0, 10}, {100, 0, 20}}, 11);
  ASSERT_EQ(r.size(), 11u);
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_NEAR(r[i].x, 10.0 * static_cast<double>(i), 1e-9);
}

TEST(StrokeTemplate, VectorIsCentredAndOfUnitLength) {
  const TemplateVector v = make_template_vector(polyline({{10, 10}, {60, 30}, {20, 90}}));
  double sx = 0, sy = 0, norm = 0;
  for (std::size_t i = 0; i < template_points; ++i) {
    sx += v[2 * i];
    sy += v[2 * i + 1];
    norm += v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1];
  }
  EXPECT_NEAR(sx, 0.0, 1e-12);
  EXPECT_NEAR(sy, 0.0, 1e-12);
  EXPECT_NEAR(norm, 1.0, 1e-12);
}

TEST(StrokeTemplate, ClosedFormRotationFindsAnyRotationButTheBoundedOneStopsAt45Degrees) {
  const StrokePoints v = polyline({{0, 0}, {50, 80}, {100, 0}});
  const StrokeShape a = make_stroke_shape(v);
  const StrokeShape small = make_stroke_shape(rotated(v, 0.5));
  const StrokeShape turned = make_stroke_shape(rotated(v, 3.0));
  EXPECT_NEAR(similarity_any_rotation(rotation_fit(a.positions, small.positions)), 1.0, 1e-9);
  EXPECT_NEAR(similarity_within_45_degrees(rotation_fit(a.positions, small.positions)), 1.0, 1e-9);
  EXPECT_NEAR(similarity_any_rotation(rotation_fit(a.positions, turned.positions)), 1.0, 1e-9);
  EXPECT_TRUE(best_rotation_beyond_45_degrees(rotation_fit(a.positions, turned.positions)));
  EXPECT_LT(similarity_within_45_degrees(rotation_fit(a.positions, turned.positions)), 0.5);
  EXPECT_NEAR(similarity_any_rotation(rotation_fit(a.directions, turned.directions)), 1.0, 1e-9);
}

TEST(StrokeTemplate, ADotGivesAFiniteVector) {
  const StrokeShape s = make_stroke_shape({{5, 5, 0}, {5, 5, 10}});
  for (const double x : s.positions) EXPECT_EQ(x, 0.0);
  for (const double x : s.directions) EXPECT_EQ(x, 0.0);
}

}  // namespace
}  // namespace sks::recognition
