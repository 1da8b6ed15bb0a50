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

TEST_F(SceneMeshUploads, AnIndexPastTheVerticesIsAProgrammingError) {
  SceneMesh bad = triangle();
  bad.indices[2] = 3;
  world_.emplace<SceneMesh>(world_.create(), bad);
  EXPECT_THROW(buffers_.update(world_), std::logic_error);
}

}  // namespace
}  // namespace sks::render
