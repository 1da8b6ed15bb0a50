#pragma once
// Spherical linear interpolation of rotations, the shorter way round, with the portable sin and
// atan2 (engine/core/portable_math.hpp) so that a camera move replays to the same bits everywhere.

#include <glm/gtc/quaternion.hpp>

namespace sks::camera {

// t = 0 gives a, t = 1 gives b (or -b, the same rotation); the result has unit length.
glm::dquat slerp(const glm::dquat& a, const glm::dquat& b, double t);

// The angle between two rotations, radians, 0 to pi.
double rotation_angle(const glm::dquat& a, const glm::dquat& b);

}  // namespace sks::camera
