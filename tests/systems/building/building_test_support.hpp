#pragma once
// Buildings made by formula for the building tests: a box of rings along its height.

#include <vector>

#include <glm/vec3.hpp>

namespace sks::building::test {

// The corners of `rings` + 1 horizontal rectangles, width along x, depth along z, base at the origin.
inline std::vector<glm::vec3> box_rings(float width, float depth, float height, int rings) {
  std::vector<glm::vec3> points;
  for (int r = 0; r <= rings; ++r) {
    const float y = height * static_cast<float>(r) / static_cast<float>(rings);
    for (const float sx : {-0.5f, 0.5f})
      for (const float sz : {-0.5f, 0.5f}) points.push_back({sx * width, y, sz * depth});
  }
  return points;
}

}  // namespace sks::building::test
