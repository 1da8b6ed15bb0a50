#include "components/scene_mesh.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/ecs/world.hpp"

namespace sks {
namespace {

// A right triangle in the xy plane, facing +z.
MeshShape triangle() {
  MeshShape shape;
  shape.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  shape.normals.assign(3, glm::vec3(0, 0, 1));
  shape.indices = {0, 1, 2};
  return shape;
}

TEST(SceneMesh, ItsBoxIsAroundThePlacedVertices) {
  const SharedShape shared(std::make_shared<const MeshShape>(triangle()));
  const SceneMesh moved = place_shape(shared, glm::scale(glm::translate(glm::mat4(1.0f), {10, 0, 5}), {3, 1, 1}));
  EXPECT_EQ(moved.lo, glm::vec3(10, 0, 5));
  EXPECT_EQ(moved.hi, glm::vec3(16, 1, 5));
  // Turned a quarter about y: x goes to -z. The box is the vertices', not the turned box's.
  const SceneMesh turned = place_shape(shared, glm::mat4_cast(glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0))));
  const float r = 2.0f * std::sqrt(0.5f);
  EXPECT_NEAR(turned.hi.x, r, 1e-5f);
  EXPECT_NEAR(turned.lo.z, -r, 1e-5f);
  EXPECT_NEAR(turned.hi.z, 0.0f, 1e-5f);
  EXPECT_TRUE(SceneMesh{}.empty());
  EXPECT_GT(SceneMesh{}.lo.x, SceneMesh{}.hi.x) << "no vertices, no box";
}

TEST(SceneMesh, NormalsStayAtRightAnglesUnderAnyScaleAndFaceOutWhenMirrored) {
  MeshShape slope;
  slope.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 1}};  // the plane y = z
  slope.indices = {0, 1, 2};
  slope.normals.assign(3, glm::normalize(glm::vec3(0, -1, 1)));
  const glm::mat4 squash = glm::scale(glm::mat4(1.0f), {1, 4, 1});
  const SceneMesh placed = place_shape(slope, squash);
  const glm::vec3 n = world_normals(placed)[0];
  const glm::vec3 edge = placed.world_position(2) - placed.world_position(0);
  EXPECT_NEAR(glm::dot(n, edge), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);

  // Mirrored in x, a shape's winding is flipped when it is read (engine/gltf): its normals, worked
  // out from that winding, point in, and the transform turns them out again.
  MeshShape flipped = triangle();
  flipped.indices = {0, 2, 1};
  flipped.normals.assign(3, glm::vec3(0, 0, -1));
  const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), {-1, 1, 1});
  EXPECT_EQ(world_normals(place_shape(flipped, mirror))[0], glm::vec3(0, 0, 1));
}

struct MeshWorld {
  ecs::World world;
  explicit MeshWorld(const SceneMesh& mesh) { world.emplace<SceneMesh>(world.create(), mesh); }
  std::uint64_t hash() { return world.state_hash().combined; }
};

TEST(SceneMesh, TheStateHashFollowsTheShapesContentAndThePlacement) {
  MeshShape other = triangle();
  other.positions[1].x = 2.5f;
  const std::uint64_t base = MeshWorld(place_shape(triangle())).hash();
  EXPECT_EQ(MeshWorld(place_shape(triangle())).hash(), base) << "equal shapes hash alike, shared or not";
  EXPECT_NE(MeshWorld(place_shape(std::move(other))).hash(), base);
  EXPECT_NE(MeshWorld(place_shape(triangle(), glm::translate(glm::mat4(1.0f), {0, 0, 1e-3f}))).hash(), base);
}

}  // namespace
}  // namespace sks
