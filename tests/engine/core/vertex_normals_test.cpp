#include "engine/core/vertex_normals.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sks {
namespace {

TEST(VertexNormals, AnUpwardQuadFacesUp) {
  const std::vector<glm::vec3> quad{{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}};  // counter-clockwise seen from +y
  const std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
  for (const glm::vec3& n : vertex_normals(quad, indices)) EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

TEST(VertexNormals, ASharedVertexAveragesByAreaAndASplitOneKeepsItsFace) {
  // A roof ridge: two slopes share the ridge vertices 1 and 2; vertex 4 is the ridge split off for a third face.
  const std::vector<glm::vec3> p{{0, 0, 0}, {1, 1, 0}, {1, 1, 1}, {0, 0, 1}, {1, 1, 0}, {2, 0, 0}, {2, 0, 1}};
  const std::vector<std::uint32_t> indices{0, 3, 2, 0, 2, 1, 1, 2, 6, 1, 6, 5};
  const std::vector<glm::vec3> n = vertex_normals(p, indices);
  // Vertex 1 is in one triangle of the left slope and two of the right, each of the same area.
  EXPECT_NEAR(n[1].x, 1.0f / std::sqrt(10.0f), 1e-6f);
  EXPECT_NEAR(n[1].y, 3.0f / std::sqrt(10.0f), 1e-6f);
  EXPECT_NEAR(n[0].x, -std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(n[0].y, std::sqrt(0.5f), 1e-6f);
  EXPECT_EQ(n[4], glm::vec3(0, 1, 0)) << "in no triangle";
}

TEST(VertexNormals, DegenerateTrianglesGiveUp) {
  const std::vector<glm::vec3> p{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(vertex_normals(p, std::vector<std::uint32_t>{0, 1, 2})[1], glm::vec3(0, 1, 0));
}

}  // namespace
}  // namespace sks
