#include "systems/building/raised_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "systems/contour/contour_extraction.hpp"
#include "systems/contour/skeleton_field.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::building {
namespace {

// The studio's shapes: the initial oval, and a ring (a shape with a hole) from a carved skeleton.
Contour oval() {
  Contour c;
  c.loops = contour::extract_contour(contour::SkeletonField(contour::initial_skeleton()), c.spacing);
  return c;
}

Contour ring() {
  Skeleton s;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    s.nodes.push_back({{static_cast<float>(640 + 200 * std::cos(a)), static_cast<float>(360 + 200 * std::sin(a))}, 40.0f});
  }
  for (int i = 0; i < n; ++i) s.edges.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>((i + 1) % n), 0});
  Contour c;
  c.loops = contour::extract_contour(contour::SkeletonField(s), c.spacing);
  return c;
}

double triangle_area(const RaisedMesh& m, std::size_t t) {
  const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
  return 0.5 * glm::length(glm::dvec3(glm::cross(b - a, c - a)));
}

// Every triangle faces the way its vertices' normals say.
void expect_normals_agree_with_winding(const RaisedMesh& m) {
  std::size_t against = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 face = glm::cross(b - a, c - a);
    if (glm::length(face) < 1e-9f) continue;
    const glm::vec3 n = m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
    if (glm::dot(face, n) <= 0.0f) ++against;
  }
  EXPECT_EQ(against, 0u) << "triangles wound against their normals";
}

// Closed: each edge, by its ends' positions, is walked once each way (no gap, no flipped face).
void expect_closed(const RaisedMesh& m) {
  using Key = std::array<float, 6>;
  std::map<Key, int> edges;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 a = m.positions[m.indices[t + k]], b = m.positions[m.indices[t + (k + 1) % 3]];
      ++edges[{a.x, a.y, a.z, b.x, b.y, b.z}];
    }
  std::size_t open = 0;
  for (const auto& [e, count] : edges) {
    const auto back = edges.find({e[3], e[4], e[5], e[0], e[1], e[2]});
    if (back == edges.end() || back->second != count) ++open;
  }
  EXPECT_EQ(open, 0u) << "edges without their opposite";
}

TEST(RaisedMesh, TheFloorHasTheFootprintsAreaAndTheRoofIsAtTheHeight) {
  const Contour shape = oval();
  const double scale = 0.1, height = 30.0;
  const RaisedMesh m = raise_footprint(shape, scale, height);
  double floor = 0.0, roof = 0.0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    if (a.y == 0.0f && b.y == 0.0f && c.y == 0.0f) floor += triangle_area(m, t);
    if (a.y == static_cast<float>(height) && b.y == a.y && c.y == a.y) roof += triangle_area(m, t);
  }
  const double footprint = footprint_area(shape) * scale * scale;
  EXPECT_NEAR(floor, footprint, 0.01 * footprint);
  EXPECT_NEAR(roof, footprint, 0.01 * footprint);
  double top = 0.0;
  for (const glm::vec3& p : m.positions) top = std::max(top, static_cast<double>(p.y));
  EXPECT_FLOAT_EQ(static_cast<float>(top), static_cast<float>(height));
}

double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(a + t * ab - p);
}

// Every sample of the contour lies within a tenth of the sample spacing of the wall, halfway up;
// the wall keeps only the samples it needs for that.
TEST(RaisedMesh, TheWallsFollowTheContourWithinATenthOfTheSampleSpacing) {
  const Contour shape = oval();
  const double scale = 0.25, height = 12.0;
  const RaisedMesh m = raise_footprint(shape, scale, height);
  std::vector<glm::dvec2> ring;  // the wall's ring halfway up, back on the canvas, in order
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (m.positions[i].y == static_cast<float>(height / 2.0) && m.normals[i].y == 0.0f)
      ring.push_back(glm::dvec2(m.positions[i].x, m.positions[i].z) / scale + m.centre_pixels);
  const std::vector<glm::vec2>& samples = shape.loops.front().points;
  ASSERT_GE(ring.size(), 8u);
  EXPECT_LT(ring.size(), samples.size() / 2) << "a smooth outline needs far fewer points than its samples";
  double worst = 0.0;
  for (const glm::vec2& q : samples) {
    double nearest = 1e9;
    for (std::size_t i = 0; i < ring.size(); ++i)
      nearest = std::min(nearest, distance_to_segment(glm::dvec2(q), ring[i], ring[(i + 1) % ring.size()]));
    worst = std::max(worst, nearest);
  }
  EXPECT_LE(worst, 0.1 * shape.spacing + 1e-4);
}

TEST(RaisedMesh, AFootprintMakesAClosedMeshFacingOut) {
  for (const Contour& shape : {oval(), ring()}) {
    const RaisedMesh m = raise_footprint(shape, 0.1, 20.0);
    expect_normals_agree_with_winding(m);
    expect_closed(m);
  }
}

TEST(RaisedMesh, AHoleIsACourtyardOpenToTheSky) {
  const Contour shape = ring();
  ASSERT_EQ(shape.loops.size(), 2u);
  const double scale = 0.1;
  const RaisedMesh m = raise_footprint(shape, scale, 10.0);
  double floor = 0.0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    if (m.positions[m.indices[t]].y == 0.0f && m.positions[m.indices[t + 1]].y == 0.0f && m.positions[m.indices[t + 2]].y == 0.0f)
      floor += triangle_area(m, t);
  EXPECT_NEAR(floor, footprint_area(shape) * scale * scale, 0.01 * footprint_area(shape) * scale * scale);
  EXPECT_LT(footprint_area(shape), std::abs(contour::signed_area(shape.loops[0].points)) - 1000.0) << "the hole is not covered";
}

TEST(RaisedMesh, AProfileRevolvesIntoAClosedRoundTower) {
  // A tall capsule standing on the canvas: 300 px high, 80 px wide.
  Skeleton s;
  s.nodes = {{{640, 520}, 40.0f}, {{640, 260}, 40.0f}};
  s.edges = {{0, 1, 0}};
  Contour profile;
  profile.loops = contour::extract_contour(contour::SkeletonField(s), profile.spacing);
  const double scale = 0.1;
  const RaisedMesh m = revolve_profile(profile, scale);
  expect_normals_agree_with_winding(m);
  expect_closed(m);
  double low = 1e9, high = -1e9, left = 1e9, right = -1e9;
  for (const glm::vec2& p : profile.loops.front().points) {
    low = std::min(low, static_cast<double>(p.y)), high = std::max(high, static_cast<double>(p.y));
    left = std::min(left, static_cast<double>(p.x)), right = std::max(right, static_cast<double>(p.x));
  }
  double top = 0.0, widest = 0.0;
  for (const glm::vec3& p : m.positions) {
    top = std::max(top, static_cast<double>(p.y));
    widest = std::max(widest, std::hypot(static_cast<double>(p.x), static_cast<double>(p.z)));
  }
  EXPECT_NEAR(top, (high - low) * scale, 0.1 * profile.spacing * scale + 1e-4) << "the profile's height, within the outline's tolerance";
  EXPECT_NEAR(widest, 0.5 * (right - left) * scale, 0.01 * (right - left) * scale) << "half the profile's width";
}

// The mesh stands on the footprint's centroid: a hole off the middle moves it the other way.
TEST(RaisedMesh, TheCentreIsTheCentroidOfTheFootprintLessItsHoles) {
  Contour shape;
  shape.loops.push_back({{{0, 0}, {100, 0}, {100, 100}, {0, 100}}, false});
  shape.loops.push_back({{{60, 35}, {60, 65}, {90, 65}, {90, 35}}, true});
  const RaisedMesh m = raise_footprint(shape, 1.0, 10.0);
  const double expected_x = (10000.0 * 50.0 - 900.0 * 75.0) / (10000.0 - 900.0);
  EXPECT_NEAR(m.centre_pixels.x, expected_x, 1e-9);
  EXPECT_NEAR(m.centre_pixels.y, 50.0, 1e-9);
}

TEST(RaisedMesh, WhatCannotBeRaisedIsRefused) {
  EXPECT_THROW(raise_footprint(Contour{}, 0.1, 10.0), std::invalid_argument);
  EXPECT_THROW(raise_footprint(oval(), 0.0, 10.0), std::invalid_argument);
  EXPECT_THROW(raise_footprint(oval(), 0.1, -1.0), std::invalid_argument);
  EXPECT_THROW(revolve_profile(oval(), 0.1, 2), std::invalid_argument);
}

}  // namespace
}  // namespace sks::building
