#include "engine/platform/glfw_input.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "engine/gfx/canvas_fit.hpp"
#include "engine/input/keys.hpp"
#include "engine/input/quantize.hpp"

namespace sks::platform {
namespace {

using input::EventKind;
using input::quantize_position;

TEST(GlfwInput, CursorInA1280x720WindowIsCanvasPixels) {
  const input::InputEvent event = cursor_event({640.5, 360.25}, {1280, 720}, 42);
  EXPECT_EQ(event.kind, EventKind::mouse_move);
  EXPECT_EQ(event.x, quantize_position(640.5));
  EXPECT_EQ(event.y, quantize_position(360.25));
  EXPECT_EQ(event.time_us, 42u);
  EXPECT_EQ(event.tick, 0u);
}

TEST(GlfwInput, CursorScalesWithA16By9Window) {
  const input::InputEvent half = cursor_event({320.0, 180.0}, {640, 360}, 0);
  EXPECT_EQ(half.x, quantize_position(640.0));
  EXPECT_EQ(half.y, quantize_position(360.0));
  const input::InputEvent twice = cursor_event({2560.0, 1440.0}, {2560, 1440}, 0);
  EXPECT_EQ(twice.x, quantize_position(1280.0));
  EXPECT_EQ(twice.y, quantize_position(720.0));
  // 1280/1920 and 720/1080 exactly, as in x * 1280 / width.
  const input::InputEvent odd = cursor_event({100.25, 33.5}, {1920, 1080}, 0);
  EXPECT_EQ(odd.x, quantize_position(100.25 * 1280.0 / 1920.0));
  EXPECT_EQ(odd.y, quantize_position(33.5 * 720.0 / 1080.0));
}

TEST(GlfwInput, CursorInALetterboxedWindowFollowsTheDrawnCanvas) {
  // A square window shows the canvas 1000 wide and 563 high, 218 from the top.
  const gfx::CanvasFit fit = gfx::fit_canvas(1000, 1000);
  EXPECT_EQ(fit.x, 0);
  EXPECT_EQ(fit.width, 1000);
  EXPECT_EQ(fit.height, 563);
  EXPECT_EQ(fit.y, 218);
  const input::InputEvent top_middle = cursor_event({500.0, 218.0}, {1000, 1000}, 0);
  EXPECT_EQ(top_middle.x, quantize_position(640.0));
  EXPECT_EQ(top_middle.y, 0);
  const input::InputEvent bottom = cursor_event({500.0, 218.0 + 563.0}, {1000, 1000}, 0);
  EXPECT_EQ(bottom.y, quantize_position(720.0));
  const input::InputEvent on_bar = cursor_event({0.0, 0.0}, {1000, 1000}, 0);
  EXPECT_LT(on_bar.y, 0);
}

TEST(GlfwInput, WideWindowHasBarsAtTheSides) {
  const gfx::CanvasFit fit = gfx::fit_canvas(2000, 720);
  EXPECT_EQ(fit.width, 1280);
  EXPECT_EQ(fit.height, 720);
  EXPECT_EQ(fit.x, 360);
  EXPECT_EQ(fit.y, 0);
  EXPECT_EQ(cursor_event({360.0, 10.0}, {2000, 720}, 0).x, 0);
}

TEST(GlfwInput, ZeroSizedWindowMapsToTheOrigin) {
  const input::InputEvent event = cursor_event({10.0, 10.0}, {0, 0}, 0);
  EXPECT_EQ(event.x, 0);
  EXPECT_EQ(event.y, 0);
}

TEST(GlfwInput, MouseButtonsAndMods) {
  const auto down = mouse_button_event(GLFW_MOUSE_BUTTON_RIGHT, GLFW_PRESS, GLFW_MOD_SHIFT | GLFW_MOD_CONTROL,
                                       {128.0, 72.0}, {1280, 720}, 7);
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->kind, EventKind::mouse_down);
  EXPECT_EQ(down->button, 1);
  EXPECT_EQ(down->mods, input::key_mod::shift | input::key_mod::ctrl);
  EXPECT_EQ(down->x, quantize_position(128.0));
  EXPECT_EQ(down->y, quantize_position(72.0));
  EXPECT_EQ(down->time_us, 7u);

  const auto up = mouse_button_event(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0, {0.0, 0.0}, {1280, 720}, 8);
  ASSERT_TRUE(up.has_value());
  EXPECT_EQ(up->kind, EventKind::mouse_up);
  EXPECT_EQ(up->button, 0);

  const auto middle = mouse_button_event(GLFW_MOUSE_BUTTON_MIDDLE, GLFW_PRESS, GLFW_MOD_ALT | GLFW_MOD_SUPER,
                                         {0.0, 0.0}, {1280, 720}, 0);
  ASSERT_TRUE(middle.has_value());
  EXPECT_EQ(middle->button, 2);
  EXPECT_EQ(middle->mods, input::key_mod::alt | input::key_mod::super);

  EXPECT_FALSE(mouse_button_event(GLFW_MOUSE_BUTTON_4, GLFW_PRESS, 0, {0.0, 0.0}, {1280, 720}, 0).has_value());
}

TEST(GlfwInput, LockModsAreDropped) {
  EXPECT_EQ(mods_from_glfw(GLFW_MOD_CAPS_LOCK | GLFW_MOD_NUM_LOCK), 0);
  EXPECT_EQ(mods_from_glfw(GLFW_MOD_CAPS_LOCK | GLFW_MOD_SHIFT), input::key_mod::shift);
}

TEST(GlfwInput, KeysPassGlfwCodesAndIgnoreRepeats) {
  const auto down = key_event(GLFW_KEY_Z, GLFW_PRESS, GLFW_MOD_CONTROL, 5);
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->kind, EventKind::key_down);
  EXPECT_EQ(down->key, 'Z');
  EXPECT_EQ(down->mods, input::key_mod::ctrl);
  const auto up = key_event(GLFW_KEY_ESCAPE, GLFW_RELEASE, 0, 6);
  ASSERT_TRUE(up.has_value());
  EXPECT_EQ(up->kind, EventKind::key_up);
  EXPECT_EQ(up->key, input::key::escape);
  EXPECT_FALSE(key_event(GLFW_KEY_Z, GLFW_REPEAT, 0, 7).has_value());
  EXPECT_FALSE(key_event(GLFW_KEY_UNKNOWN, GLFW_PRESS, 0, 7).has_value());
}

TEST(GlfwInput, ScrollIsQuantizedSteps) {
  const input::InputEvent event = scroll_event(0.5, -1.0, 9);
  EXPECT_EQ(event.kind, EventKind::scroll);
  EXPECT_EQ(event.x, 128);
  EXPECT_EQ(event.y, -256);
}

TEST(GlfwInput, WindowEvents) {
  const input::InputEvent resize = resize_event(1920, 1080, 1);
  EXPECT_EQ(resize.kind, EventKind::window_resize);
  EXPECT_EQ(resize.x, 1920);
  EXPECT_EQ(resize.y, 1080);
  EXPECT_EQ(focus_event(true, 2).kind, EventKind::window_focus);
  EXPECT_EQ(focus_event(false, 2).kind, EventKind::window_blur);
  EXPECT_EQ(close_event(3).kind, EventKind::window_close);
  EXPECT_EQ(close_event(3).time_us, 3u);
}

TEST(GlfwInput, ElapsedMicroseconds) {
  EXPECT_EQ(elapsed_us(0.0, 1.6e-6), 2u);  // rounded to the nearest microsecond
  EXPECT_EQ(elapsed_us(0.25, 0.75), 500'000u);
  EXPECT_EQ(elapsed_us(2.0, 1.0), 0u);
  EXPECT_EQ(elapsed_us(0.0, 3.25), 3'250'000u);
}

}  // namespace
}  // namespace sks::platform
