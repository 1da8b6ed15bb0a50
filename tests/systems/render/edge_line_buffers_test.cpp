#include "systems/render/edge_line_buffers.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "components/deformed_mesh.hpp"
#include "engine/platform/headless_context.hpp"
#include "tests/support/test_sites.hpp"

namespace sks::render {
namespace {

TEST(EdgeLineBuffers, AShapePlacedManyTimesHasItsLinesBuiltOnce) {
  platform::HeadlessContext context({16, 16});
  EdgeLineBuffers edges(context.gl());
  ecs::World world;
  const SharedShape box(std::make_shared<const MeshShape>(test::box_shape({0, 0, 0}, {2, 3, 4})));
  std::vector<ecs::Entity> copies;
  for (int i = 0; i < 10; ++i) {
    copies.push_back(world.create());
    world.emplace<SceneMesh>(copies.back(), place_shape(box, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 10.0f * static_cast<float>(i)))));
  }
  const ecs::Entity ground = world.create();
  world.emplace<SceneMesh>(ground, test::square_mesh(50.0f));
  edges.update(world, ground);
  ASSERT_EQ(edges.lines().size(), 10u) << "the ground that runs on to the horizon has none";
  EXPECT_EQ(edges.upload_count(), 1u);
  EXPECT_EQ(edges.lines()[4].lines, edges.lines()[0].lines);
  EXPECT_EQ(edges.lines()[4].model[3].z, 40.0f) << "drawn where each copy stands";
  EXPECT_EQ(edges.lines()[0].lines->index_count, 12 * 6) << "a box's twelve creases, a quad each";

  world.emplace<DeformedMesh>(copies[2], DeformedMesh{world_positions(world.read<SceneMesh>(copies[2])),
                                                      world_normals(world.read<SceneMesh>(copies[2])), 1});
  edges.update(world, ground);
  EXPECT_EQ(edges.upload_count(), 2u) << "a deformed copy gets lines of its own";
  EXPECT_NE(edges.lines()[2].lines, edges.lines()[0].lines);
  EXPECT_EQ(edges.lines()[2].model, glm::mat4(1.0f));
  edges.update(world, ground);
  EXPECT_EQ(edges.upload_count(), 2u) << "and again only for a new revision";
  world.remove<DeformedMesh>(copies[2]);
  edges.update(world, ground);
  EXPECT_EQ(edges.lines()[2].lines, edges.lines()[0].lines) << "back at rest, the shared lines again";
}

}  // namespace
}  // namespace sks::render
