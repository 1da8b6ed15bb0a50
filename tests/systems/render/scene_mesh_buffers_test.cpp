#include "systems/render/scene_mesh_buffers.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "components/deformed_mesh.hpp"
#include "engine/platform/headless_context.hpp"

namespace sks::render {
namespace {

MeshShape triangle_shape() {
  MeshShape mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.indices = {0, 1, 2};
  return mesh;
}

// A triangle of its own, not shared with any other.
SceneMesh triangle() { return place_shape(triangle_shape()); }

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

  world_.emplace<DeformedMesh>(a, DeformedMesh{triangle_shape().positions, triangle_shape().normals, 1});
  EXPECT_TRUE(buffers_.update(world_));
  EXPECT_EQ(buffers_.upload_count(), 3u);
  EXPECT_FALSE(buffers_.update(world_));
  world_.get<DeformedMesh>(a).revision = 2;
  EXPECT_TRUE(buffers_.update(world_));
  EXPECT_EQ(buffers_.upload_count(), 4u);
  world_.remove<DeformedMesh>(a);
  EXPECT_TRUE(buffers_.update(world_)) << "back to the rest shape";
  EXPECT_EQ(buffers_.upload_count(), 4u) << "which is still uploaded";
}

TEST_F(SceneMeshUploads, AShapePlacedManyTimesIsUploadedOnce) {
  const SharedShape shared(std::make_shared<const MeshShape>(triangle_shape()));
  std::vector<ecs::Entity> copies;
  for (int i = 0; i < 50; ++i) {
    copies.push_back(world_.create());
    world_.emplace<SceneMesh>(copies.back(), place_shape(shared, glm::translate(glm::mat4(1.0f), glm::vec3(10.0f * static_cast<float>(i), 0, 0))));
  }
  EXPECT_TRUE(buffers_.update(world_));
  EXPECT_EQ(buffers_.upload_count(), 1u);
  EXPECT_EQ(buffers_.shape_count(), 1u);
  EXPECT_EQ(buffers_.meshes()[7]->model[3].x, 70.0f) << "each copy drawn where it is placed";
  EXPECT_EQ(buffers_.meshes()[7]->centre.x, 70.5f);

  // A deformed copy gets vertices of its own (world space, drawn at the identity); the rest keep sharing.
  world_.emplace<DeformedMesh>(copies[3], DeformedMesh{world_positions(world_.read<SceneMesh>(copies[3])), triangle_shape().normals, 1});
  EXPECT_TRUE(buffers_.update(world_));
  EXPECT_EQ(buffers_.upload_count(), 2u);
  EXPECT_TRUE(buffers_.meshes()[3]->deformed());
  EXPECT_EQ(buffers_.meshes()[3]->model, glm::mat4(1.0f));
  EXPECT_NE(&buffers_.meshes()[3]->drawn(), &buffers_.meshes()[4]->drawn());
  EXPECT_EQ(&buffers_.meshes()[2]->drawn(), &buffers_.meshes()[4]->drawn());

  for (const ecs::Entity e : copies) world_.destroy(e);
  buffers_.update(world_);
  EXPECT_EQ(buffers_.shape_count(), 0u) << "a shape nothing places is released";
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
  const ecs::Entity far = world_.create();
  world_.emplace<SceneMesh>(far, place_shape(triangle_shape(), glm::translate(glm::mat4(1.0f), glm::vec3(100, 0, 0))));
  buffers_.update(world_);
  EXPECT_EQ(buffers_.changed_box().hi.x, 101.0f) << "both came";
  buffers_.update(world_);
  EXPECT_TRUE(buffers_.changed_box().empty) << "nothing changed";

  DeformedMesh stretched{triangle_shape().positions, triangle_shape().normals, 1};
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
  MeshShape bad = triangle_shape();
  bad.indices[2] = 3;
  world_.emplace<SceneMesh>(world_.create(), place_shape(std::move(bad)));
  EXPECT_THROW(buffers_.update(world_), std::logic_error);
}

}  // namespace
}  // namespace sks::render
