#include "systems/building/skeleton_deformation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "engine/core/portable_math.hpp"
#include "tests/systems/building/building_test_support.hpp"

namespace sks::building {
namespace {

// A 60 m tower, 10 m by 6 m, base centred at the origin.
const BuildingFrame tower = fit_building_frame(test::box_rings(10.0f, 6.0f, 60.0f, 24));

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(SkeletonDeformation, NoDeformationLeavesEveryPointAndNormal) {
  const SkeletonDeformation none(tower, {});
  for (const glm::dvec3 p : {glm::dvec3{5, 0, 3}, glm::dvec3{-5, 30, 3}, glm::dvec3{2, 60, -3}}) {
    expect_near(none.position(p), p, 1e-12);
    expect_near(none.vertex(p, {1, 0, 0}).normal, {1, 0, 0}, 1e-12);
  }
}

TEST(SkeletonDeformation, StretchScalesTheHeightOnly) {
  BuildingDeformation d;
  d.stretch = 1.5;
  const SkeletonDeformation stretched(tower, d);
  expect_near(stretched.position({5, 60, 3}), {5, 90, 3}, 1e-9);
  expect_near(stretched.position({-5, 20, -3}), {-5, 30, -3}, 1e-9);
  expect_near(stretched.vertex({5, 30, 3}, {1, 0, 0}).normal, {1, 0, 0}, 1e-12);
}

// Bent by 90 degrees toward +x, the skeleton is a quarter circle of radius L / (pi/2): the top
// ends L (2/pi) over and up, its tangent horizontal, and the roof faces +x.
TEST(SkeletonDeformation, AQuarterBendEndsOnAQuarterCircle) {
  BuildingDeformation d;
  d.bend_angle_deg = 90.0;
  const SkeletonDeformation bent(tower, d);
  ASSERT_NEAR(bent.bend_angle(), pi / 2.0, 1e-12) << "a 60 m tower 10 m wide does not fold at 90 degrees";
  const double r = 60.0 / (pi / 2.0);
  expect_near(bent.position({0, 60, 0}), {r, r, 0}, 1e-9);
  expect_near(bent.vertex({0, 60, 0}, {0, 1, 0}).normal, {1, 0, 0}, 1e-9);
  // The cross-section turns with the tangent: the roof's +x edge comes down by its half-width.
  expect_near(bent.position({5, 60, 0}), {r, r - 5, 0}, 1e-9);
}

TEST(SkeletonDeformation, StretchKeepsTheBaseFixed) {
  BuildingDeformation d;
  d.stretch = 0.4;
  const SkeletonDeformation shrunk(tower, d);
  for (const glm::dvec3 p : {glm::dvec3{5, 0, 3}, glm::dvec3{-5, 0, -3}, glm::dvec3{0, 0, 0}}) expect_near(shrunk.position(p), p, 1e-12);
}

// The roof's normal turns by exactly the bend angle, toward the bend direction, for any angle.
TEST(SkeletonDeformation, ABendOfAngleATurnsTheTopNormalByA) {
  for (const double angle : {5.0, 20.0, 35.0, 60.0}) {
    for (const double direction : {0.0, 45.0, 200.0}) {
      BuildingDeformation d;
      d.bend_angle_deg = angle;
      d.bend_direction_deg = direction;
      const glm::dvec3 n = SkeletonDeformation(tower, d).vertex({1, 60, -1}, {0, 1, 0}).normal;
      EXPECT_NEAR(std::acos(n.y) * 180.0 / pi, angle, 1e-6) << angle << " " << direction;
      const double toward = std::atan2(-n.z, n.x) * 180.0 / pi;
      EXPECT_NEAR(std::remainder(toward - direction, 360.0), 0.0, 1e-6) << angle << " " << direction;
    }
  }
}

TEST(SkeletonDeformation, BendDirectionTurnsAnticlockwiseFromAbove) {
  BuildingDeformation d;
  d.bend_angle_deg = 30.0;
  d.bend_direction_deg = 90.0;
  const glm::dvec3 top = SkeletonDeformation(tower, d).position({0, 60, 0});
  EXPECT_NEAR(top.x, 0.0, 1e-9);
  EXPECT_LT(top.z, -10.0) << "90 degrees leans toward -z";
}

TEST(SkeletonDeformation, TwistTurnsEachRingByItsShareOfTheTwist) {
  BuildingDeformation d;
  d.twist_deg = 90.0;
  const SkeletonDeformation twisted(tower, d);
  expect_near(twisted.position({5, 60, 0}), {0, 60, -5}, 1e-9);  // anticlockwise from above: +x to -z
  expect_near(twisted.position({5, 0, 0}), {5, 0, 0}, 1e-12);
  const double h = std::sqrt(0.5) * 5.0;
  expect_near(twisted.position({5, 30, 0}), {h, 30, -h}, 1e-9);
}

TEST(SkeletonDeformation, ABumpWidensAroundItsHeightOnly) {
  BuildingDeformation d;
  d.bumps = {{0.5, 0.2, 0.5}, {0.9, 0.05, -2.0}};
  const SkeletonDeformation bumped(tower, d);
  expect_near(bumped.position({4, 30, 2}), {6, 30, 3}, 1e-9);
  expect_near(bumped.position({4, 6, 2}), {4, 6, 2}, 1e-12);  // outside the extent
  expect_near(bumped.position({4, 54, 2}), {4 * min_widening, 54, 2 * min_widening}, 1e-9);  // deflating stops at a tenth
}

TEST(SkeletonDeformation, ABendTooTightToStandIsLimited) {
  BuildingDeformation d;
  d.bend_angle_deg = 3000.0;
  const SkeletonDeformation bent(tower, d);
  EXPECT_NEAR(bent.bend_angle(), max_bend_curvature_share * 60.0 / 5.0, 1e-9);
}

// The cofactor normal agrees with the normal of the deformed surface found by finite
// differences, on every face of the box, for all deformations at once.
TEST(SkeletonDeformation, NormalsFollowTheDeformedSurface) {
  BuildingDeformation d;
  d.stretch = 1.3;
  d.bend_angle_deg = 50.0;
  d.bend_direction_deg = 30.0;
  d.twist_deg = -70.0;
  d.bumps = {{0.4, 0.3, 0.35}};
  const SkeletonDeformation shaped(tower, d);
  struct Face {
    glm::dvec3 point, normal, u, v;  // u x v = normal
  };
  const Face faces[] = {{{5, 24, 1}, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-5, 33, -2}, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                        {{2, 41, 3}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{-1, 12, -3}, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                        {{1, 60, -1}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}}};
  const double step = 1e-4;
  for (const Face& f : faces) {
    const glm::dvec3 du = (shaped.position(f.point + f.u * step) - shaped.position(f.point - f.u * step)) / (2 * step);
    const glm::dvec3 dv = (shaped.position(f.point + f.v * step) - shaped.position(f.point - f.v * step)) / (2 * step);
    const glm::dvec3 expected = glm::normalize(glm::cross(du, dv));
    const glm::dvec3 n = shaped.vertex(f.point, f.normal).normal;
    EXPECT_GT(glm::dot(n, expected), 1.0 - 1e-8) << f.point.x << " " << f.point.y << " " << f.point.z;
  }
}

TEST(SkeletonDeformation, AMeshIsDeformedVertexByVertex) {
  const std::vector<glm::vec3> box = test::box_rings(10.0f, 6.0f, 60.0f, 24);
  const std::vector<glm::vec3> normals(box.size(), glm::vec3(0, 1, 0));
  BuildingDeformation d;
  d.twist_deg = 45.0;
  const SkeletonDeformation twisted(tower, d);
  std::vector<glm::vec3> positions, out_normals;
  deform_mesh(twisted, box, normals, positions, out_normals);
  ASSERT_EQ(positions.size(), box.size());
  for (std::size_t i = 0; i < box.size(); ++i) {
    const glm::vec3 expected = twisted.position(glm::dvec3(box[i]));
    EXPECT_EQ(positions[i], expected) << i;
  }
}

}  // namespace
}  // namespace sks::building
