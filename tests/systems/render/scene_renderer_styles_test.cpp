// The drawing styles, pixel by pixel: outlined draws dark lines on a building's silhouette and
// creases and none behind a nearer one; sketch draws on paper; V presses move the style on.

#include <gtest/gtest.h>

#include <cstdlib>

#include "components/building.hpp"
#include "components/presentation_style.hpp"
#include "components/selected.hpp"
#include "components/sun.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "game/presentation/scene/scene_setup.hpp"
#include "systems/render/scene_renderer.hpp"
#include "tests/support/test_sites.hpp"

namespace sks::render {
namespace {

constexpr int size = 200;

int luminance(const std::uint8_t* p) { return (p[0] * 3 + p[1] * 6 + p[2]) / 10; }

// A pale box on pale ground, seen from a corner above, and a red one in front hiding part of it.
game::PresentationScene boxes(bool with_front_box, bool with_back_box = true) {
  game::PresentationScene site;
  site.scenery.push_back(test::ground_square(80.0f, {0.7f, 0.7f, 0.68f, 1.0f}));
  game::SceneBuilding back;
  back.building.name = "back";
  back.mesh = test::painted(test::box_shape({-5, 0, -5}, {5, 12, 5}), plain_material({0.8f, 0.8f, 0.8f, 1.0f}));
  if (with_back_box) site.buildings.push_back(back);
  if (with_front_box) {
    game::SceneBuilding front = back;
    front.building.name = "front";
    // On the line of sight.
    front.mesh = test::painted(test::box_shape({11, 0, 17}, {17, 30, 23}), plain_material({0.8f, 0.05f, 0.05f, 1.0f}));
    site.buildings.push_back(front);
  }
  Viewpoint view;
  view.position = {28, 18, 40};
  view.orientation = glm::quatLookAt(glm::normalize(glm::vec3(0, 6, 0) - view.position), glm::vec3(0, 1, 0));
  view.yfov = 0.7f;
  site.viewpoints = {view};
  site.sun.direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.4f));
  return site;
}

class StyleRendering : public ::testing::Test {
 protected:
  gfx::Rgba8Image render(const game::PresentationScene& site, DrawingStyle style, std::uint32_t presses = 0,
                         bool select_buildings = false) {
    ecs::World world;
    game::add_scene_to_world(world, site);
    if (presses > 0) world.singleton<PresentationStyle>().steps = presses;
    std::vector<ecs::Entity> buildings;
    world.view<const Building>().each([&](ecs::Entity e, const Building&) { buildings.push_back(e); });
    // Selected from a later tick on: fully highlighted now, as a selection that has faded in.
    if (select_buildings)
      for (ecs::Entity e : buildings) world.emplace<Selected>(e, Selected{static_cast<std::uint32_t>(world.tick()) + 1});
    SceneRenderer renderer(context_.gl(), 1024);
    SceneRenderOptions options;
    options.viewpoint = 0u;
    options.style = style;
    renderer.render(world, size, size, options);
    stats_ = renderer.last_frame();
    return context_.read_pixels();
  }
  // Pixels much darker than anything the shaded style draws there.
  static int dark_pixels(const gfx::Rgba8Image& image, int threshold = 50) {
    int n = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) n += luminance(image.pixel(x, y)) < threshold ? 1 : 0;
    return n;
  }
  platform::HeadlessContext context_{{size, size}};
  SceneFrameStats stats_;
};

TEST_F(StyleRendering, OutlinedDrawsDarkLinesOnTheSilhouetteAndCreases) {
  const game::PresentationScene site = boxes(false);
  const gfx::Rgba8Image shaded = render(site, DrawingStyle::shaded);
  EXPECT_EQ(stats_.line_draws, 0u);
  const gfx::Rgba8Image outlined = render(site, DrawingStyle::outlined);
  EXPECT_EQ(stats_.style, DrawingStyle::outlined);
  EXPECT_EQ(stats_.line_draws, 1u) << "the box; the ground's border is no edge of the site";
  EXPECT_EQ(dark_pixels(shaded), 0);
  EXPECT_GT(dark_pixels(outlined), 150) << "the box's outline and its visible vertical crease";
  // Along the box's top silhouette, straight up from the picture's centre: a dark pixel where the
  // roof meets the sky.
  int top_line = 0;
  for (int y = 0; y < size / 2; ++y) top_line += luminance(outlined.pixel(size / 2, y)) < 50 ? 1 : 0;
  EXPECT_GE(top_line, 2) << "the roof's far and near edges";
}

TEST_F(StyleRendering, LinesBehindANearerBuildingStayHidden) {
  const gfx::Rgba8Image alone = render(boxes(false), DrawingStyle::outlined);
  const gfx::Rgba8Image covered = render(boxes(true), DrawingStyle::shaded);  // the front box is red
  const gfx::Rgba8Image hidden = render(boxes(true), DrawingStyle::outlined);
  const gfx::Rgba8Image front_only = render(boxes(true, false), DrawingStyle::outlined);
  const auto red = [&](int x, int y) {
    const std::uint8_t* p = covered.pixel(x, y);
    return p[0] > 2 * p[1] + 40;
  };
  // Inside the front box (three pixels in from its outline), no line shows but its own.
  int inside = 0, behind = 0;
  for (int y = 3; y < size - 3; ++y)
    for (int x = 3; x < size - 3; ++x) {
      bool interior = true;
      for (int dy = -3; dy <= 3 && interior; ++dy)
        for (int dx = -3; dx <= 3 && interior; ++dx) interior = red(x + dx, y + dy);
      if (!interior) continue;
      ++inside;
      behind += luminance(hidden.pixel(x, y)) < 50 && luminance(front_only.pixel(x, y)) >= 50 ? 1 : 0;
    }
  int lines_there = 0;  // of the back box alone, where the front box will stand
  for (int y = 3; y < size - 3; ++y)
    for (int x = 3; x < size - 3; ++x) lines_there += red(x, y) && luminance(alone.pixel(x, y)) < 50 ? 1 : 0;
  ASSERT_GT(inside, 500);
  ASSERT_GT(lines_there, 20) << "the front box must hide some of the back box's lines";
  EXPECT_EQ(behind, 0);
}

TEST_F(StyleRendering, SketchDrawsOnPaperWithGraphiteLines) {
  const gfx::Rgba8Image sketch = render(boxes(false), DrawingStyle::sketch);
  const std::uint8_t* sky = sketch.pixel(5, 5);
  EXPECT_GT(sky[0], 230);
  EXPECT_LT(std::abs(sky[0] - sky[2]), 16) << "paper, not blue sky";
  EXPECT_GT(dark_pixels(sketch, 90), 100) << "graphite lines";
  EXPECT_EQ(stats_.line_draws, 1u);
}

TEST_F(StyleRendering, TheSelectionShowsInEveryStyle) {
  for (DrawingStyle style : {DrawingStyle::shaded, DrawingStyle::outlined, DrawingStyle::sketch}) {
    const gfx::Rgba8Image plain = render(boxes(false), style);
    const gfx::Rgba8Image selected = render(boxes(false), style, 0, true);
    int tinted = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const std::uint8_t* a = plain.pixel(x, y);
        const std::uint8_t* b = selected.pixel(x, y);
        tinted += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 24 ? 1 : 0;
      }
    EXPECT_GT(tinted, 500) << "style " << static_cast<int>(style);
  }
}

TEST_F(StyleRendering, VPressesMoveTheStartingStyleOn) {
  EXPECT_EQ(shown_style(DrawingStyle::shaded, nullptr), DrawingStyle::shaded);
  render(boxes(false), DrawingStyle::shaded, 1);
  EXPECT_EQ(stats_.style, DrawingStyle::outlined);
  render(boxes(false), DrawingStyle::outlined, 1);
  EXPECT_EQ(stats_.style, DrawingStyle::sketch);
  render(boxes(false), DrawingStyle::sketch, 5);
  EXPECT_EQ(stats_.style, DrawingStyle::outlined) << "round and round: shaded, outlined, sketch";
}

}  // namespace
}  // namespace sks::render
