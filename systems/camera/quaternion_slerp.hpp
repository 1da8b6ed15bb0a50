#pragma once
// Face of systems/camera (tests/house_rules_test.cpp lists it): other capabilities may include it.
// Spherical linear interpolation of rotations, the shorter way round, with the portable sin and
// atan2 (engine/core/portable_math.hpp) so that a camera move replays to the same bits everywhere.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace sks::camera {

// t = 0 gives a, t = 1 gives b (or -b, the same rotation); the result has unit length.
glm::dquat slerp(const glm::dquat& a, const glm::dquat& b, double t);

// Spherical interpolation of two points about a centre: the direction from the centre turns along
// the great circle (about +y when the two are opposite) while the distance changes linearly, so
// a camera swings around the site instead of cutting through it.
glm::dvec3 swing(const glm::dvec3& centre, const glm::dvec3& from, const glm::dvec3& to, double t);

// v turned by the unit quaternion q: v + 2w (q x v) + 2 q x (q x v).
glm::dvec3 rotate(const glm::dquat& q, const glm::dvec3& v);

// The angle between two rotations, radians, 0 to pi.
double rotation_angle(const glm::dquat& a, const glm::dquat& b);

}  // namespace sks::camera
