#include "systems/render/scene_mesh_buffers.hpp"

#include <gtest/gtest.h>

#include "components/deformed_mesh.hpp"
#include "engine/platform/headless_context.hpp"

namespace sks::render {
namespace {

SceneMesh triangle() {
  SceneMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.indices = {0, 1, 2};
  return mesh;
}

class SceneMeshUploads : public ::testing::Test {
 protected:
  platform::HeadlessContext context_{{16, 16}};
  SceneMeshBuffers buffers_{context_.gl()};
  ecs::World world_;
};

TEST_F(SceneMeshUploads, OnceEachThenOnlyForANewDeformedRevision) {
  const ecs::Entity a = world_.create();
  world_.emplace<SceneMesh>(a, triangle());
  world_.emplace<SceneMesh>(world_.create(), triangle());
  EXPECT_TRUE(buffers_.update(world_));
  EXPECT_EQ(buffers_.upload_count(), 2u);
  EXPECT_FALSE(buffers_.update(world_));
  EXPECT_EQ(buffers_.upload_count(), 2u);

  world_.emplace<DeformedMesh>(a, DeformedMesh{triangle().positions, triangle().normals, 1});
  EXPECT_TRUE(buffers_.update(world_));
  EXPECT_EQ(buffers_.upload_count(), 3u);
  EXPECT_FALSE(buffers_.update(world_));
  world_.get<DeformedMesh>(a).revision = 2;
  EXPECT_TRUE(buffers_.update(world_));
  EXPECT_EQ(buffers_.upload_count(), 4u);
  world_.remove<DeformedMesh>(a);
  EXPECT_TRUE(buffers_.update(world_)) << "back to the rest shape";
  EXPECT_EQ(buffers_.upload_count(), 5u);
}

TEST_F(SceneMeshUploads, AMeshThatGoesIsDropped) {
  const ecs::Entity a = world_.create();
  world_.emplace<SceneMesh>(a, triangle());
  buffers_.update(world_);
  world_.destroy(a);
  EXPECT_TRUE(buffers_.update(world_));
  EXPECT_TRUE(buffers_.meshes().empty());
}

TEST_F(SceneMeshUploads, TheChangedBoxHoldsWhereAMeshWasAndIsAndItsBoundsFollowItsDeformation) {
  const ecs::Entity a = world_.create();
  world_.emplace<SceneMesh>(a, triangle());
  SceneMesh far_mesh = triangle();
  for (glm::vec3& p : far_mesh.positions) p += glm::vec3(100, 0, 0);
  const ecs::Entity far = world_.create();
  world_.emplace<SceneMesh>(far, far_mesh);
  buffers_.update(world_);
  EXPECT_EQ(buffers_.changed_box().hi.x, 101.0f) << "both came";
  buffers_.update(world_);
  EXPECT_TRUE(buffers_.changed_box().empty) << "nothing changed";

  DeformedMesh stretched{triangle().positions, triangle().normals, 1};
  stretched.positions[2].y = 8.0f;
  world_.emplace<DeformedMesh>(a, stretched);
  EXPECT_TRUE(buffers_.update(world_));
  const SceneMeshBuffers::Box& box = buffers_.changed_box();
  EXPECT_FALSE(box.empty);
  EXPECT_EQ(box.lo, glm::vec3(0, 0, 0));
  EXPECT_EQ(box.hi, glm::vec3(1, 8, 0)) << "the rest shape and the stretched one, not the far mesh";
  EXPECT_EQ(buffers_.meshes()[0]->centre.y + buffers_.meshes()[0]->half_size.y, 8.0f) << "bounds of what is drawn";

  world_.destroy(far);
  buffers_.update(world_);
  EXPECT_EQ(buffers_.changed_box().lo.x, 100.0f) << "where the mesh that went was";
}

TEST_F(SceneMeshUploads, AnIndexPastTheVerticesIsAProgrammingError) {
  SceneMesh bad = triangle();
  bad.indices[2] = 3;
  world_.emplace<SceneMesh>(world_.create(), bad);
  EXPECT_THROW(buffers_.update(world_), std::logic_error);
}

}  // namespace
}  // namespace sks::render
