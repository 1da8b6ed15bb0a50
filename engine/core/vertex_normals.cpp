#include "engine/core/vertex_normals.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace sks {

std::vector<glm::vec3> vertex_normals(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices) {
  std::vector<glm::dvec3> sums(positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::dvec3 a(positions[indices[t]]), b(positions[indices[t + 1]]), c(positions[indices[t + 2]]);
    const glm::dvec3 twice_area = glm::cross(b - a, c - a);  // its length is twice the area: the weight
    for (std::size_t k = 0; k < 3; ++k) sums[indices[t + k]] += twice_area;
  }
  std::vector<glm::vec3> normals(positions.size());
  for (std::size_t i = 0; i < sums.size(); ++i) {
    const double length = std::sqrt(glm::dot(sums[i], sums[i]));
    normals[i] = length > 0.0 ? glm::vec3(sums[i] / length) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return normals;
}

}  // namespace sks
