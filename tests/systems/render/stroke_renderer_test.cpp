#include "systems/render/stroke_renderer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "components/pointer.hpp"
#include "components/stroke.hpp"
#include "engine/input/event.hpp"
#include "engine/platform/headless_context.hpp"
#include "systems/render/render_style.hpp"

namespace sks::render {
namespace {

std::uint8_t byte_of(float unit) { return static_cast<std::uint8_t>(unit * 255.0f + 0.5f); }

bool near(const std::uint8_t* pixel, style::Rgb colour, int tolerance = 1) {
  return std::abs(pixel[0] - byte_of(colour.r)) <= tolerance && std::abs(pixel[1] - byte_of(colour.g)) <= tolerance &&
         std::abs(pixel[2] - byte_of(colour.b)) <= tolerance;
}
bool is_ink(const std::uint8_t* pixel) { return near(pixel, style::ink, 2); }
bool is_paper(const std::uint8_t* pixel) { return near(pixel, style::paper); }
bool is_inked(const std::uint8_t* pixel) { return pixel[0] < 128; }  // more ink than paper

Stroke straight_stroke(glm::vec2 from, glm::vec2 to, float pressure, std::uint32_t sequence = 0, int samples = 9) {
  Stroke stroke;
  stroke.sequence = sequence;
  stroke.width = 12.0f;
  stroke.finished = true;
  for (int i = 0; i < samples; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(samples - 1);
    stroke.points.push_back({from + (to - from) * t, pressure, {0.0f, 0.0f}, static_cast<std::uint64_t>(i) * 8000});
  }
  return stroke;
}

int inked_run_down_column(const gfx::Rgba8Image& image, int x, int y_from, int y_to) {
  int count = 0;
  for (int y = y_from; y < y_to; ++y) count += is_inked(image.pixel(x, y)) ? 1 : 0;
  return count;
}

class StrokeRendering : public ::testing::Test {
 protected:
  gfx::Rgba8Image render_at(int width, int height) {
    platform::HeadlessContext context({width, height});
    StrokeRenderer renderer;
    renderer.render(world_, width, height);
    return context.read_pixels();
  }

  void add(const Stroke& stroke) { world_.emplace<Stroke>(world_.create(), stroke); }

  ecs::World world_;
};

TEST_F(StrokeRendering, InkOnTheCentreLinePaperFarAway) {
  add(straight_stroke({200, 300}, {1000, 300}, 1.0f));
  const gfx::Rgba8Image image = render_at(1280, 720);
  for (const int x : {210, 400, 640, 990}) EXPECT_TRUE(is_ink(image.pixel(x, 300))) << "x " << x;
  EXPECT_TRUE(is_paper(image.pixel(640, 100)));
  EXPECT_TRUE(is_paper(image.pixel(100, 300)));
  EXPECT_TRUE(is_paper(image.pixel(1100, 300)));
  EXPECT_TRUE(is_paper(image.pixel(0, 0)));
  EXPECT_TRUE(is_paper(image.pixel(1279, 719)));
  EXPECT_EQ(image.pixel(640, 100)[3], 255);
}

TEST_F(StrokeRendering, RoundCapsReachPastTheEnds) {
  add(straight_stroke({200, 300}, {1000, 300}, 1.0f));  // radius 6
  const gfx::Rgba8Image image = render_at(1280, 720);
  EXPECT_TRUE(is_inked(image.pixel(196, 300)));
  EXPECT_TRUE(is_paper(image.pixel(196, 294)));  // the corner of a square cap would be inked
  EXPECT_TRUE(is_paper(image.pixel(190, 300)));
}

TEST_F(StrokeRendering, FullPressureIsWiderThanALightTouch) {
  add(straight_stroke({200, 200}, {1000, 200}, 1.0f, 0));
  add(straight_stroke({200, 500}, {1000, 500}, 0.2f, 1));
  const gfx::Rgba8Image image = render_at(1280, 720);
  const int heavy = inked_run_down_column(image, 640, 170, 230);
  const int light = inked_run_down_column(image, 640, 470, 530);
  EXPECT_GE(heavy, 11);  // 2 * stroke_radius(width 12, pressure 1) = 12 pixels
  EXPECT_LE(heavy, 13);
  EXPECT_GE(light, 4);  // 2 * 0.5 * 12 * (0.25 + 0.75 * 0.2) = 4.8 pixels
  EXPECT_LE(light, 6);
  EXPECT_GT(heavy, light);
}

TEST_F(StrokeRendering, HiddenAndEraserStrokesAreNotDrawn) {
  const gfx::Rgba8Image blank = render_at(1280, 720);
  Stroke hidden = straight_stroke({200, 300}, {1000, 300}, 1.0f, 0);
  hidden.hidden = true;
  add(hidden);
  Stroke eraser = straight_stroke({200, 400}, {1000, 400}, 1.0f, 1);
  eraser.kind = StrokeKind::eraser;
  add(eraser);
  const gfx::Rgba8Image image = render_at(1280, 720);
  EXPECT_EQ(image.pixels, blank.pixels);
  EXPECT_TRUE(is_paper(image.pixel(640, 300)));
}

TEST_F(StrokeRendering, RenderingTwiceGivesIdenticalBytes) {
  Stroke curve;
  curve.width = 9.0f;
  for (int i = 0; i < 40; ++i) {
    const float t = static_cast<float>(i) / 39.0f;
    curve.points.push_back({{150.0f + 900.0f * t, 360.0f + 200.0f * std::sin(t * 9.0f)}, t, {0, 0}, 0});
  }
  add(curve);
  add(straight_stroke({100, 100}, {1100, 650}, 0.6f, 1));
  add(straight_stroke({640, 50}, {640, 50}, 0.8f, 2, 1));  // a dot
  PointerState& pointer = world_.singleton<PointerState>();
  pointer.position = {500, 500};
  pointer.in_range = true;
  pointer.from_pen = true;

  platform::HeadlessContext context({1280, 720});
  StrokeRenderer renderer;
  renderer.render(world_, 1280, 720);
  const gfx::Rgba8Image first = context.read_pixels();
  renderer.render(world_, 1280, 720);
  const gfx::Rgba8Image second = context.read_pixels();
  EXPECT_EQ(first.pixels, second.pixels);
  StrokeRenderer other_renderer;
  other_renderer.render(world_, 1280, 720);
  EXPECT_EQ(context.read_pixels().pixels, first.pixels);
}

TEST_F(StrokeRendering, RenderingDoesNotChangeTheWorld) {
  add(straight_stroke({200, 300}, {1000, 300}, 1.0f));
  world_.singleton<PointerState>().in_range = true;
  const ecs::StateHash before = world_.state_hash(ecs::HashMode::full);
  (void)render_at(1280, 720);
  const ecs::StateHash after = world_.state_hash(ecs::HashMode::full);
  EXPECT_EQ(after.combined, before.combined);
  EXPECT_EQ(after.parts, before.parts);
}

TEST_F(StrokeRendering, HalfSizeFramebufferShowsTheStrokeAtHalfTheCoordinates) {
  add(straight_stroke({200, 300}, {1000, 300}, 1.0f));
  const gfx::Rgba8Image full = render_at(1280, 720);
  const gfx::Rgba8Image half = render_at(640, 360);
  EXPECT_TRUE(is_inked(full.pixel(640, 300)));
  EXPECT_TRUE(is_inked(half.pixel(320, 150)));
  EXPECT_TRUE(is_inked(half.pixel(101, 150)));
  EXPECT_TRUE(is_inked(half.pixel(499, 150)));
  EXPECT_TRUE(is_paper(half.pixel(320, 50)));
  EXPECT_TRUE(is_paper(half.pixel(90, 150)));
  EXPECT_TRUE(is_paper(half.pixel(510, 150)));
  const int full_width = inked_run_down_column(full, 640, 250, 350);
  const int half_width = inked_run_down_column(half, 320, 125, 175);
  EXPECT_NEAR(half_width * 2, full_width, 2);
}

TEST_F(StrokeRendering, OtherAspectsAreLetterboxed) {
  add(straight_stroke({0, 0}, {1280, 0}, 1.0f));  // along the canvas' top edge
  const gfx::Rgba8Image image = render_at(1000, 1000);
  // The canvas is 1000x563 at y = 218: bars above and below, paper in the middle.
  EXPECT_TRUE(near(image.pixel(500, 100), style::letterbox));
  EXPECT_TRUE(near(image.pixel(500, 900), style::letterbox));
  EXPECT_TRUE(is_paper(image.pixel(500, 500)));
  EXPECT_TRUE(is_inked(image.pixel(500, 219)));
  EXPECT_TRUE(near(image.pixel(500, 216), style::letterbox));  // the stroke is clipped to the canvas
}

TEST_F(StrokeRendering, PenPointerInRangeDrawsARing) {
  PointerState& pointer = world_.singleton<PointerState>();
  pointer.position = {400, 400};
  pointer.in_range = true;
  pointer.from_pen = true;
  const gfx::Rgba8Image image = render_at(1280, 720);
  EXPECT_TRUE(is_paper(image.pixel(400, 400)));
  const std::uint8_t* on_ring = image.pixel(406, 400);
  EXPECT_GT(on_ring[2], on_ring[0] + 60) << "the pointer ring is blue";
  EXPECT_TRUE(is_paper(image.pixel(414, 400)));
}

TEST_F(StrokeRendering, EraserPointerIsABiggerRedRing) {
  PointerState& pointer = world_.singleton<PointerState>();
  pointer.position = {400, 400};
  pointer.in_range = true;
  pointer.from_pen = true;
  pointer.pen_flags = input::pen_flag::eraser | input::pen_flag::in_range;
  const gfx::Rgba8Image image = render_at(1280, 720);
  EXPECT_TRUE(is_paper(image.pixel(406, 400)));
  const std::uint8_t* on_ring = image.pixel(414, 400);
  EXPECT_GT(on_ring[0], on_ring[2] + 60) << "the eraser ring is red";
}

TEST_F(StrokeRendering, PenOutOfRangeHidesThePointerButAMouseShowsIt) {
  PointerState& pointer = world_.singleton<PointerState>();
  pointer.position = {400, 400};
  pointer.in_range = false;
  pointer.from_pen = true;
  const gfx::Rgba8Image pen_away = render_at(1280, 720);
  EXPECT_TRUE(is_paper(pen_away.pixel(406, 400)));
  world_.singleton<PointerState>().from_pen = false;
  const gfx::Rgba8Image mouse = render_at(1280, 720);
  EXPECT_FALSE(is_paper(mouse.pixel(406, 400)));
}

TEST_F(StrokeRendering, NoContextIsAClearError) {
  EXPECT_THROW(StrokeRenderer renderer, std::logic_error);
}

TEST_F(StrokeRendering, EmptyFramebufferDrawsNothingAndDoesNotFail) {
  platform::HeadlessContext context({8, 8});
  StrokeRenderer renderer;
  EXPECT_NO_THROW(renderer.render(world_, 0, 0));
}

}  // namespace
}  // namespace sks::render

namespace sks::render {
namespace {

// One renderer kept across frames, as the window keeps it, must draw what a fresh one draws.
TEST_F(StrokeRendering, AKeptRendererDrawsWhatAFreshOneDraws) {
  platform::HeadlessContext context({640, 360});
  StrokeRenderer kept;
  auto fresh_frame = [&] {
    StrokeRenderer fresh;
    fresh.render(world_, 640, 360);
    return context.read_pixels().pixels;
  };
  auto kept_frame = [&] {
    kept.render(world_, 640, 360);
    return context.read_pixels().pixels;
  };
  add(straight_stroke({100, 100}, {600, 120}, 0.8f, 1));
  EXPECT_EQ(kept_frame(), fresh_frame());
  // A stroke still being drawn grows every frame.
  Stroke active = straight_stroke({100, 400}, {300, 420}, 0.5f, 2);
  active.finished = false;
  const ecs::Entity drawing = world_.create();
  world_.emplace<Stroke>(drawing, active);
  EXPECT_EQ(kept_frame(), fresh_frame());
  world_.get<Stroke>(drawing).points.push_back({{500, 500}, 0.9f, {0, 0}, 99000});
  world_.get<Stroke>(drawing).finished = true;
  EXPECT_EQ(kept_frame(), fresh_frame()) << "finished: it joins the cache";
  world_.get<Stroke>(drawing).hidden = true;
  EXPECT_EQ(kept_frame(), fresh_frame()) << "undone: the cache is rebuilt without it";
}

// A save's result (a notice from the window, not the World) is drawn on a HUD line at the top-left.
TEST_F(StrokeRendering, TheWindowsNoticeShowsOnAHudLineAndOnlyWhileThereIsOne) {
  platform::HeadlessContext context({640, 360});
  StrokeRenderer renderer;
  renderer.draw(world_, 640, 360, 1.0);
  const gfx::Rgba8Image plain = context.read_pixels();
  renderer.set_notice("not saved: /gone/shape.json: no such folder");
  renderer.draw(world_, 640, 360, 1.0);
  const gfx::Rgba8Image noticed = context.read_pixels();
  int changed_top = 0, changed_below = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 640; ++x) {
      const bool differs = plain.pixel(x, y)[0] != noticed.pixel(x, y)[0] || plain.pixel(x, y)[2] != noticed.pixel(x, y)[2];
      (y < 40 ? changed_top : changed_below) += differs ? 1 : 0;
    }
  EXPECT_GT(changed_top, 500) << "the notice's text and panel";
  EXPECT_EQ(changed_below, 0) << "nothing else moves";
  renderer.set_notice("");
  renderer.draw(world_, 640, 360, 1.0);
  const gfx::Rgba8Image cleared = context.read_pixels();
  EXPECT_EQ(std::vector<std::uint8_t>(cleared.pixels.begin(), cleared.pixels.end()),
            std::vector<std::uint8_t>(plain.pixels.begin(), plain.pixels.end()));
}

}  // namespace
}  // namespace sks::render
