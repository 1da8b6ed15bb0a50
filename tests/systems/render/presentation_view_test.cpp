// The presentation as the presenter sees it, in frames rendered headless (OSMesa) from the demo
// site: the HUD names the gesture being drawn, the stroke shows over the site, the canvas keeps
// its aspect with bars, frames between ticks blend the camera, and each operator of a scripted
// presentation (stretch, bend, twist, inflate, deflate, next viewpoint) is checked in the pixels
// of the selected building, whose highlight tells it apart.

#include "systems/render/presentation_view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "components/presentation_camera.hpp"
#include "components/selected.hpp"
#include "engine/gfx/canvas_fit.hpp"
#include "engine/platform/headless_context.hpp"
#include "systems/camera/camera_system.hpp"
#include "systems/render/camera_blend.hpp"
#include "tests/game/presentation_test_support.hpp"

namespace sks::render {
namespace {

using test::play;
using test::Script;

// 4:3, so that the 16:9 canvas has a bar above and below.
constexpr int frame_width = 640;
constexpr int frame_height = 480;

struct Silhouette {
  std::vector<int> left, right;  // per frame row; left > right: the row has none of it
  int top = -1, bottom = -1;
  int count = 0;

  int width(int row) const { return right[row] - left[row] + 1; }
};

int luminance(const std::uint8_t* p) { return (p[0] * 3 + p[1] * 6 + p[2]) / 10; }

class PresentationFrames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = std::make_unique<platform::HeadlessContext>(platform::HeadlessOptions{frame_width, frame_height});
    context_->make_current();
    view_ = std::make_unique<PresentationView>(context_->gl(), 1024);
  }
  static void TearDownTestSuite() {
    view_.reset();
    context_.reset();
  }

  static gfx::Rgba8Image frame(const ecs::World& world, double between_ticks = 1.0) {
    view_->draw(world, frame_width, frame_height, between_ticks);
    return context_->read_pixels();
  }

  // The site alone, as the view draws it: no strokes, no HUD line.
  static gfx::Rgba8Image site_frame(const ecs::World& world) {
    SceneRenderOptions options;
    options.canvas = true;
    view_->scene().render(world, frame_width, frame_height, options);
    return context_->read_pixels();
  }

  // A canvas point in frame pixels.
  static glm::ivec2 in_frame(glm::dvec2 canvas) {
    const gfx::CanvasFit fit = gfx::fit_canvas(frame_width, frame_height);
    return {fit.x + static_cast<int>(canvas.x * fit.width / 1280.0), fit.y + static_cast<int>(canvas.y * fit.height / 720.0)};
  }

  // The pixels the selected building's highlight changes: the building as drawn, where it shows.
  static Silhouette selected_silhouette(Simulation& s) {
    ecs::World& world = s.world();
    const std::optional<ecs::Entity> selected = selected_entity(world);
    EXPECT_TRUE(selected.has_value()) << "nothing is selected";
    if (!selected) return {};
    const gfx::Rgba8Image lit = site_frame(world);
    const Selected kept = world.read<Selected>(*selected);
    world.remove<Selected>(*selected);
    const gfx::Rgba8Image plain = site_frame(world);
    world.emplace<Selected>(*selected, kept);
    Silhouette out;
    out.left.assign(frame_height, frame_width);
    out.right.assign(frame_height, -1);
    for (int y = 0; y < frame_height; ++y)
      for (int x = 0; x < frame_width; ++x) {
        const std::uint8_t* a = lit.pixel(x, y);
        const std::uint8_t* b = plain.pixel(x, y);
        if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) <= 12) continue;
        out.left[y] = std::min(out.left[y], x);
        out.right[y] = std::max(out.right[y], x);
        if (out.top < 0) out.top = y;
        out.bottom = y;
        ++out.count;
      }
    return out;
  }

  static std::optional<ecs::Entity> selected_entity(const ecs::World& world) {
    const ecs::Pool<Selected>* pool = world.find_pool<Selected>();
    if (pool == nullptr || pool->size() == 0) return std::nullopt;
    return pool->entities()[0];
  }

  // The demo site with the most visible building whose top shows tapped (selected), and the
  // highlight faded in.
  static Simulation with_target_selected(test::Target& target) {
    Simulation s = test::demo_presentation();
    target = test::most_visible(s.world(), 100.0);
    Script script(s);
    script.tap(target.centre());
    script.wait(30);
    play(s, script.done());
    return s;
  }

  static std::unique_ptr<platform::HeadlessContext> context_;
  static std::unique_ptr<PresentationView> view_;
};

std::unique_ptr<platform::HeadlessContext> PresentationFrames::context_;
std::unique_ptr<PresentationView> PresentationFrames::view_;

// A stroke still being drawn: no pen up, so it stays on screen with its hint.
std::string unfinished_stroke(int first_tick, glm::dvec2 from, glm::dvec2 to) {
  std::string text;
  for (int i = 0; i <= 14; ++i) {
    const glm::dvec2 p = from + (to - from) * (i / 14.0);
    text += "at " + std::to_string(first_tick + i) + " pen " + (i == 0 ? "down " : "move ") + std::to_string(p.x) + " " +
            std::to_string(p.y) + (i == 0 ? " pressure 0.8" : "") + "\n";
  }
  return text + "at " + std::to_string(first_tick + 16) + " end\n";
}

TEST_F(PresentationFrames, TheHudNamesTheGestureBeingDrawnAndTheStrokeShowsOverTheSite) {
  test::Target target;
  Simulation s = with_target_selected(target);
  const glm::dvec2 from = target.centre() + glm::dvec2(0, 40);
  const glm::dvec2 to = target.centre() - glm::dvec2(0, 80);
  const gfx::Rgba8Image before = frame(s.world());
  play(s, unfinished_stroke(static_cast<int>(s.next_tick()) + 2, from, to));
  EXPECT_NE(presentation_hud_text(s.world()).find("| drawing: up ("), std::string::npos) << presentation_hud_text(s.world());
  const gfx::Rgba8Image during = frame(s.world());
  const glm::ivec2 middle = in_frame(0.5 * (from + to));
  EXPECT_LT(luminance(during.pixel(middle.x, middle.y)), 60) << "ink on the building";
  EXPECT_GT(luminance(before.pixel(middle.x, middle.y)), 100) << "the building, lit, before the stroke";
}

TEST_F(PresentationFrames, TheCanvasKeepsItsAspectWithBarsAsThePointerIsMapped) {
  Simulation s = test::demo_presentation();
  const gfx::Rgba8Image image = frame(s.world());
  const gfx::CanvasFit fit = gfx::fit_canvas(frame_width, frame_height);
  ASSERT_EQ(fit.y, 60);
  const std::uint8_t* bar = image.pixel(frame_width / 2, fit.y / 2);
  EXPECT_NEAR(bar[0], 204, 2) << "the letterbox colour above the canvas";
  const std::uint8_t* below = image.pixel(frame_width / 2, frame_height - fit.y / 2);
  EXPECT_EQ(std::vector<int>(bar, bar + 3), std::vector<int>(below, below + 3));
  // The building under the first viewpoint's most visible box is where the id buffer has it.
  const test::Target target = test::most_visible(s.world());
  const glm::ivec2 centre = in_frame(target.centre());
  EXPECT_NE(std::vector<int>(image.pixel(centre.x, centre.y), image.pixel(centre.x, centre.y) + 3),
            std::vector<int>(bar, bar + 3));
}

TEST_F(PresentationFrames, AFrameBetweenTwoTicksShowsTheCameraBetweenTheirPoses) {
  Simulation s = test::demo_presentation();
  ecs::World& world = s.world();
  PresentationCamera& camera = world.singleton<PresentationCamera>();
  const PresentationCamera first = camera;
  view_->before_tick(world);
  camera.position += glm::vec3(8.0f, 0.0f, 0.0f);
  const gfx::Rgba8Image at_start = frame(world, 0.0);
  const gfx::Rgba8Image at_end = frame(world, 1.0);
  const PresentationCamera second = camera;
  camera = first;
  view_->before_tick(world);
  const gfx::Rgba8Image first_pose = frame(world, 1.0);
  EXPECT_EQ(at_start.pixels, first_pose.pixels) << "between_ticks 0 is the previous tick's pose";
  EXPECT_NE(at_end.pixels, first_pose.pixels);
  camera = second;
}

TEST_F(PresentationFrames, AnUpwardStrokeRaisesTheSelectedBuildingsTop) {
  test::Target target;
  Simulation s = with_target_selected(target);
  const Silhouette before = selected_silhouette(s);
  Script script(s);
  script.line(target.centre() + glm::dvec2(0, 40), target.centre() - glm::dvec2(0, 80));
  play(s, script.done());
  const Silhouette after = selected_silhouette(s);
  ASSERT_GT(before.count, 500);
  EXPECT_LT(after.top, before.top - (before.bottom - before.top) / 10) << "top row " << before.top << " -> " << after.top;
  EXPECT_NEAR(after.bottom, before.bottom, 2) << "the base stays on the ground";
}

TEST_F(PresentationFrames, ASidewaysStrokeBendsTheTopThatWay) {
  test::Target target;
  Simulation s = with_target_selected(target);
  const Silhouette before = selected_silhouette(s);
  Script script(s);
  script.line(target.centre() - glm::dvec2(60, 0), target.centre() + glm::dvec2(60, 0));
  play(s, script.done());
  const Silhouette after = selected_silhouette(s);
  // Right edges: a building at the frame's edge is cut off on the left.
  const int upper = before.top + (before.bottom - before.top) / 5;
  const int base = before.bottom - 2;
  EXPECT_GT(after.right[upper], before.right[upper] + 6) << "the upper part leans right, row " << upper;
  EXPECT_NEAR(after.right[base], before.right[base], 2) << "the base stays";
}

TEST_F(PresentationFrames, ACircleTwistsTheBuildingAboveItsBase) {
  test::Target target;
  Simulation s = with_target_selected(target);
  const Silhouette before = selected_silhouette(s);
  Script script(s);
  script.circle(target.centre(), 50, false);
  play(s, script.done());
  const Silhouette after = selected_silhouette(s);
  const int near_top = before.top + (before.bottom - before.top) / 8;
  const int base = before.bottom - 2;
  EXPECT_GT(std::abs(after.width(near_top) - before.width(near_top)), 2) << "a turned box shows another width";
  EXPECT_NEAR(after.width(base), before.width(base), 2) << "the base does not turn";
}

TEST_F(PresentationFrames, InflationWidensTheBuildingThereAndDeflationNarrowsIt) {
  test::Target target;
  Simulation s = with_target_selected(target);
  const Silhouette before = selected_silhouette(s);
  const double width = target.high.x - target.low.x;
  Script inflate(s);
  inflate.key("I");
  inflate.line(target.centre(), target.centre() + glm::dvec2(width, 0));
  play(s, inflate.done());
  const Silhouette inflated = selected_silhouette(s);
  const int bump_row = in_frame(target.centre()).y;
  EXPECT_GT(inflated.width(bump_row), before.width(bump_row) + 2) << "row " << bump_row;
  Script deflate(s);
  const glm::dvec2 lower = target.centre() + glm::dvec2(0, 30);
  deflate.line(lower - glm::dvec2(width, 0), lower);
  play(s, deflate.done());
  const Silhouette deflated = selected_silhouette(s);
  const int dent_row = in_frame(lower).y;
  EXPECT_LT(deflated.width(dent_row), inflated.width(dent_row) - 1) << "row " << dent_row;
}

TEST_F(PresentationFrames, AChevronEndsOnTheNextViewpointsPicture) {
  Simulation s = test::demo_presentation();
  Script script(s);
  script.stroke({{600, 300}, {640, 330}, {680, 360}, {640, 390}, {600, 420}});
  script.wait(static_cast<int>(systems::camera_move_ticks));
  play(s, script.done());
  const gfx::Rgba8Image shown = frame(s.world());
  SceneRenderOptions from_viewpoint;
  from_viewpoint.canvas = true;
  from_viewpoint.viewpoint = 1;
  view_->scene().render(s.world(), frame_width, frame_height, from_viewpoint);
  const gfx::Rgba8Image expected = context_->read_pixels();
  int different = 0;
  const int below_hud = 120;  // the HUD line differs: the reference has none
  for (int y = below_hud; y < frame_height; ++y)
    for (int x = 0; x < frame_width; ++x)
      if (std::abs(shown.pixel(x, y)[0] - expected.pixel(x, y)[0]) > 3) ++different;
  EXPECT_LT(different, frame_width * (frame_height - below_hud) / 200) << "at most 0.5 % of the pixels";
}

}  // namespace
}  // namespace sks::render
