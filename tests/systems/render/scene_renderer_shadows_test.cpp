// Shadows at any site size: a post's shadow beside the camera keeps its contrast among 1,600 and
// 15,876 towers (a hundred and a thousand times the demo site's buildings, two and six kilometres
// a side) as on a small site, and moving the camera redraws only the cascades that follow it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "components/building.hpp"
#include "components/presentation_camera.hpp"
#include "components/sun.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "game/presentation/scene/scene_setup.hpp"
#include "systems/render/scene_camera.hpp"
#include "systems/render/scene_renderer.hpp"
#include "tests/support/test_sites.hpp"

namespace sks::render {
namespace {

constexpr int width = 480;
constexpr int height = 270;
const glm::vec3 sun_direction = glm::normalize(glm::vec3(-0.36f, -0.8f, -0.48f));
const glm::vec3 post_lo{0.0f, 0.0f, 0.0f};
const glm::vec3 post_hi{0.5f, 5.0f, 0.5f};

// A post near the origin, seen from 14 m away, and around it (beyond 100 m) `rows` x `rows`
// towers 50 m apart on ground that covers them all.
game::PresentationScene site(int rows) {
  game::PresentationScene scene;
  const float half = 50.0f * static_cast<float>(rows) / 2.0f + 100.0f;
  scene.scenery.push_back(test::ground_square(half, {0.6f, 0.6f, 0.58f, 1.0f}));
  game::SceneBuilding post;
  post.building.name = "post";
  post.mesh = test::painted(test::box_shape(post_lo, post_hi), plain_material({0.8f, 0.8f, 0.8f, 1.0f}));
  scene.buildings.push_back(post);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < rows; ++j) {
      const float x = 50.0f * (static_cast<float>(i) - static_cast<float>(rows - 1) / 2.0f);
      const float z = 50.0f * (static_cast<float>(j) - static_cast<float>(rows - 1) / 2.0f);
      if (std::abs(x) < 100.0f && std::abs(z) < 100.0f) continue;
      game::SceneBuilding tower;
      tower.building.name = "tower";
      const float top = 20.0f + static_cast<float>((i * 7 + j * 3) % 5) * 10.0f;
      tower.mesh = test::painted(test::box_shape({x - 10, 0, z - 10}, {x + 10, top, z + 10}), plain_material({0.7f, 0.7f, 0.7f, 1.0f}));
      scene.buildings.push_back(tower);
    }
  Viewpoint view;
  view.position = {8.5f, 4, -8.7f};
  view.orientation = glm::quatLookAt(glm::normalize(glm::vec3(-1.1f, 0, -1.5f) - view.position), glm::vec3(0, 1, 0));
  view.yfov = 0.8f;
  scene.viewpoints = {view};
  scene.sun.direction = sun_direction;
  return scene;
}

int luminance(const std::uint8_t* p) { return (p[0] * 3 + p[1] * 6 + p[2]) / 10; }

struct Pixel {
  int x, y;
};

Pixel project(const ecs::World& world, glm::vec3 p) {
  const SceneCamera camera = scene_camera(world, static_cast<float>(width) / static_cast<float>(height), 0u);
  const glm::vec4 clip = camera.projection * camera.view * glm::vec4(p, 1.0f);
  return {static_cast<int>((clip.x / clip.w * 0.5f + 0.5f) * width), static_cast<int>((0.5f - clip.y / clip.w * 0.5f) * height)};
}

// How much darker the post's shadow is than the ground a metre and a half beside it, at points
// along the shadow: the smallest ratio of lit to shadowed luminance.
double weakest_contrast(const ecs::World& world, const gfx::Rgba8Image& image) {
  const glm::vec3 across = glm::normalize(glm::cross(sun_direction, glm::vec3(0, 1, 0)));
  double weakest = 1e9;
  for (const float up : {1.5f, 2.5f, 3.5f}) {
    const glm::vec3 on_post{0.25f, up, 0.25f};
    const glm::vec3 on_ground = on_post - sun_direction * (up / sun_direction.y);
    const Pixel shadowed = project(world, on_ground);
    const Pixel lit = project(world, on_ground + 1.5f * across);
    EXPECT_TRUE(shadowed.x >= 0 && shadowed.x < width && shadowed.y >= 0 && shadowed.y < height);
    EXPECT_TRUE(lit.x >= 0 && lit.x < width && lit.y >= 0 && lit.y < height);
    const int dark = luminance(image.pixel(shadowed.x, shadowed.y));
    const int bright = luminance(image.pixel(lit.x, lit.y));
    weakest = std::min(weakest, static_cast<double>(bright) / std::max(dark, 1));
  }
  return weakest;
}

class SiteShadows : public ::testing::Test {
 protected:
  double contrast(int rows) {
    ecs::World world;
    game::add_scene_to_world(world, site(rows));
    SceneRenderer renderer(context_.gl());
    SceneRenderOptions options;
    options.viewpoint = 0u;
    renderer.render(world, width, height, options);
    return weakest_contrast(world, context_.read_pixels());
  }
  platform::HeadlessContext context_{{width, height}};
};

TEST_F(SiteShadows, APostsShadowKeepsItsContrastOnSitesAHundredAndAThousandTimesLarger) {
  const double small = contrast(4);
  const double large = contrast(40);
  const double huge = contrast(126);
  EXPECT_GT(small, 1.6) << "the post's shadow on a small site";
  EXPECT_GT(large, 1.6) << "the post's shadow among 1,600 towers";
  EXPECT_GT(large, 0.85 * small);
  EXPECT_GT(huge, 0.85 * small) << "the post's shadow among 15,876 towers, six kilometres a side";
}

TEST_F(SiteShadows, MovingTheCameraRedrawsOnlyTheCascadesThatFollowIt) {
  const game::PresentationScene large = site(40);
  ecs::World world;
  game::add_scene_to_world(world, large);
  SceneRenderer renderer(context_.gl());
  SceneRenderOptions options;
  options.viewpoint = 0u;
  renderer.render(world, width, height, options);
  EXPECT_EQ(renderer.last_frame().shadow_layers, 3);
  renderer.render(world, width, height, options);
  EXPECT_EQ(renderer.last_frame().shadow_layers, 0) << "nothing moved";
  PresentationCamera camera;
  camera.orientation = large.viewpoints[0].orientation;
  camera.yfov = large.viewpoints[0].yfov;
  camera.position = large.viewpoints[0].position + glm::vec3(0.6f, 0.0f, -0.4f);
  options.viewpoint.reset();
  options.camera = camera;
  renderer.render(world, width, height, options);
  EXPECT_EQ(renderer.last_frame().shadow_layers, 0) << "a step stays within the cascades' guard band";
  camera.position = large.viewpoints[0].position + glm::vec3(40.0f, 0.0f, -30.0f);
  options.camera = camera;
  renderer.render(world, width, height, options);
  EXPECT_GE(renderer.last_frame().shadow_layers, 1) << "fifty metres on, the nearest cascade is drawn again";
  EXPECT_LE(renderer.last_frame().shadow_layers, 2) << "the site's cascade does not follow the camera";
}

TEST_F(SiteShadows, AChangeFarFromTheCameraRedrawsOnlyTheSitesCascade) {
  ecs::World world;
  game::add_scene_to_world(world, site(40));
  std::vector<ecs::Entity> buildings;
  world.view<const Building>().each([&](ecs::Entity e, const Building&) { buildings.push_back(e); });
  SceneRenderer renderer(context_.gl());
  SceneRenderOptions options;
  options.viewpoint = 0u;
  renderer.render(world, width, height, options);
  world.destroy(buildings.back());  // a tower a kilometre away
  renderer.render(world, width, height, options);
  EXPECT_EQ(renderer.last_frame().shadow_layers, 1);
  world.destroy(buildings.front());  // the post beside the camera
  renderer.render(world, width, height, options);
  EXPECT_EQ(renderer.last_frame().shadow_layers, 3);
}

}  // namespace
}  // namespace sks::render
