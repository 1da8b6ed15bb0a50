#include "engine/core/view_volume.hpp"

#include <glm/vec4.hpp>

namespace sks {

bool may_be_seen(glm::vec3 centre, glm::vec3 half_size, const glm::mat4& view_projection, bool test_depth) {
  // Clip space: a point is inside when -w <= x, y, z <= w. Count, per plane, the corners beyond it.
  int beyond[6] = {0, 0, 0, 0, 0, 0};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 sign{(corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f, (corner & 4) ? 1.0f : -1.0f};
    const glm::vec4 p = view_projection * glm::vec4(centre + sign * half_size, 1.0f);
    for (int axis = 0; axis < (test_depth ? 3 : 2); ++axis) {
      beyond[2 * axis] += p[axis] < -p.w ? 1 : 0;
      beyond[2 * axis + 1] += p[axis] > p.w ? 1 : 0;
    }
  }
  for (const int count : beyond)
    if (count == 8) return false;
  return true;
}

}  // namespace sks
