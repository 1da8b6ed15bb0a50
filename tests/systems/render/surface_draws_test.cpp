#include "systems/render/surface_draws.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/platform/headless_context.hpp"

namespace sks::render {
namespace {

SceneMesh triangle_at(float x, std::vector<SurfaceAlpha> alphas) {
  MeshShape mesh;
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {{x, 0, 0}, {x + 1, 0, 0}, {x, 1, 0}});
    mesh.normals.insert(mesh.normals.end(), 3, glm::vec3(0, 0, 1));
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
    SurfaceMaterial material;
    material.alpha = alphas[i];
    mesh.parts.push_back({static_cast<std::uint32_t>(3 * i), 3, material});
  }
  return place_shape(std::move(mesh));
}

TEST(SurfaceDraws, OpaqueThenCutOutsThenGlassFromFarToNear) {
  platform::HeadlessContext context({16, 16});
  SceneMeshBuffers buffers(context.gl());
  ecs::World world;
  world.emplace<SceneMesh>(world.create(), triangle_at(0, {SurfaceAlpha::blend, SurfaceAlpha::opaque}));
  world.emplace<SceneMesh>(world.create(), triangle_at(50, {SurfaceAlpha::blend, SurfaceAlpha::mask}));
  world.emplace<SceneMesh>(world.create(), triangle_at(20, {SurfaceAlpha::blend}));
  buffers.update(world);
  const SurfaceDraws draws = surface_draws(buffers.meshes(), glm::vec3(-100, 0, 0));
  ASSERT_EQ(draws.opaque.size(), 1u);
  ASSERT_EQ(draws.cutout.size(), 1u);
  ASSERT_EQ(draws.see_through.size(), 3u);
  EXPECT_EQ(draws.opaque[0].part->first_index, 3u);
  EXPECT_EQ(draws.cutout[0].mesh, buffers.meshes()[1].get());
  EXPECT_EQ(draws.see_through[0].mesh, buffers.meshes()[1].get()) << "the farthest first";
  EXPECT_EQ(draws.see_through[1].mesh, buffers.meshes()[2].get());
  EXPECT_EQ(draws.see_through[2].mesh, buffers.meshes()[0].get());
}

SceneMesh box(glm::vec3 lo, glm::vec3 hi) {
  MeshShape mesh;
  mesh.positions = {lo, {hi.x, lo.y, lo.z}, {lo.x, hi.y, hi.z}, hi};
  mesh.normals.assign(4, glm::vec3(0, 1, 0));
  mesh.indices = {0, 1, 2, 1, 3, 2};
  mesh.parts.push_back({0, 6, SurfaceMaterial{}});
  return place_shape(std::move(mesh));
}

TEST(SurfaceDraws, OpaquePartsGoNearToFarAndFlatGroundCoverLastInItsOwnOrder) {
  platform::HeadlessContext context({16, 16});
  SceneMeshBuffers buffers(context.gl());
  ecs::World world;
  world.emplace<SceneMesh>(world.create(), box({-100, 0, -100}, {100, 0.2f, 100}));  // lawn
  world.emplace<SceneMesh>(world.create(), box({80, 0, 0}, {90, 30, 10}));           // far tower
  world.emplace<SceneMesh>(world.create(), box({-10, 0.2f, -10}, {10, 0.25f, 10}));  // court on the lawn
  world.emplace<SceneMesh>(world.create(), box({-60, 0, 0}, {-50, 30, 10}));         // near tower
  world.emplace<SceneMesh>(world.create(), box({0, 0, 0}, {10, 30, 10}));            // middle tower
  buffers.update(world);
  const auto& meshes = buffers.meshes();
  const SurfaceDraws draws = surface_draws(meshes, glm::vec3(-200, 20, 5));
  ASSERT_EQ(draws.opaque.size(), 5u);
  EXPECT_EQ(draws.opaque[0].mesh, meshes[3].get()) << "the nearest first";
  EXPECT_EQ(draws.opaque[1].mesh, meshes[4].get());
  EXPECT_EQ(draws.opaque[2].mesh, meshes[1].get());
  EXPECT_EQ(draws.opaque[3].mesh, meshes[0].get()) << "then the ground cover, the lawn before the court on it";
  EXPECT_EQ(draws.opaque[4].mesh, meshes[2].get());
  const SurfaceDraws from_the_other_side = surface_draws(meshes, glm::vec3(200, 20, 5));
  EXPECT_EQ(from_the_other_side.opaque[0].mesh, meshes[1].get());
  EXPECT_EQ(from_the_other_side.opaque[3].mesh, meshes[0].get());
}

TEST(SurfaceDraws, WithAViewMeshesWhollyOutsideItAreLeftOut) {
  platform::HeadlessContext context({16, 16});
  SceneMeshBuffers buffers(context.gl());
  ecs::World world;
  world.emplace<SceneMesh>(world.create(), box({-100, 0, -100}, {100, 0.2f, 100}));  // ground under the eye
  world.emplace<SceneMesh>(world.create(), box({-5, 0, -60}, {5, 30, -50}));          // ahead
  world.emplace<SceneMesh>(world.create(), box({-5, 0, 50}, {5, 30, 60}));            // behind
  world.emplace<SceneMesh>(world.create(), box({80, 0, -60}, {90, 30, -50}));         // far off to the side
  world.emplace<SceneMesh>(world.create(), box({-2, 0, -3000}, {2, 10, -2990}));      // past the far plane
  buffers.update(world);
  const glm::vec3 eye{0, 2, 0};
  const glm::mat4 view_projection =
      glm::perspective(0.8f, 16.0f / 9.0f, 0.5f, 2000.0f) * glm::lookAt(eye, glm::vec3(0, 2, -1), glm::vec3(0, 1, 0));
  const SurfaceDraws seen = surface_draws(buffers.meshes(), eye, &view_projection);
  ASSERT_EQ(seen.opaque.size(), 2u);
  EXPECT_EQ(seen.opaque[0].mesh, buffers.meshes()[1].get());
  EXPECT_EQ(seen.opaque[1].mesh, buffers.meshes()[0].get());
  EXPECT_EQ(surface_draws(buffers.meshes(), eye).opaque.size(), 5u) << "without a view, everything";
}

TEST(SurfaceDraws, AMeshWithoutPartsIsOneOpaquePart) {
  platform::HeadlessContext context({16, 16});
  SceneMeshBuffers buffers(context.gl());
  ecs::World world;
  MeshShape mesh = triangle_at(0, {SurfaceAlpha::opaque}).geometry();
  mesh.parts.clear();
  world.emplace<SceneMesh>(world.create(), place_shape(std::move(mesh)));
  buffers.update(world);
  const SurfaceDraws draws = surface_draws(buffers.meshes(), glm::vec3(0.0f));
  ASSERT_EQ(draws.opaque.size(), 1u);
  EXPECT_EQ(draws.opaque[0].part->index_count, 3u);
  EXPECT_EQ(draws.opaque[0].part->material.base_color, glm::vec4(1.0f));
}

TEST(SurfaceDraws, APartPastTheIndicesIsRefused) {
  platform::HeadlessContext context({16, 16});
  SceneMeshBuffers buffers(context.gl());
  ecs::World world;
  MeshShape mesh = triangle_at(0, {SurfaceAlpha::opaque}).geometry();
  mesh.parts[0].index_count = 6;
  world.emplace<SceneMesh>(world.create(), place_shape(std::move(mesh)));
  EXPECT_THROW(buffers.update(world), std::logic_error);
}

TEST(SurfaceDraws, CopiesOfAShapeGoTogetherFromWhereTheNearestIs) {
  platform::HeadlessContext context({16, 16});
  SceneMeshBuffers buffers(context.gl());
  ecs::World world;
  const SharedShape tree(box({0, 0, 0}, {2, 6, 2}).shape);
  const auto tree_at = [&](float x) { return place_shape(tree, glm::translate(glm::mat4(1.0f), glm::vec3(x, 0, 0))); };
  world.emplace<SceneMesh>(world.create(), tree_at(40));                  // 0
  world.emplace<SceneMesh>(world.create(), box({20, 0, 0}, {22, 9, 2}));  // 1: a tower between the trees
  world.emplace<SceneMesh>(world.create(), tree_at(10));                  // 2
  world.emplace<SceneMesh>(world.create(), tree_at(60));                  // 3
  buffers.update(world);
  const SurfaceDraws draws = surface_draws(buffers.meshes(), glm::vec3(0.0f));
  ASSERT_EQ(draws.opaque.size(), 4u);
  const auto& m = buffers.meshes();
  EXPECT_EQ(draws.opaque[0].mesh, m[2].get()) << "the nearest tree";
  EXPECT_EQ(draws.opaque[1].mesh, m[0].get()) << "the other trees after it, near to far";
  EXPECT_EQ(draws.opaque[2].mesh, m[3].get());
  EXPECT_EQ(draws.opaque[3].mesh, m[1].get()) << "the tower, nearer than two of the trees, after them";
}

}  // namespace
}  // namespace sks::render
