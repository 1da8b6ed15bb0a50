// A real GLFW window (under Xvfb in ctest) replays the demo script; the frames it reads back
// from its framebuffer must show the drawing, and agree with the headless renderer.

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "engine/gfx/image_io.hpp"
#include "game/commands/commands.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/game_test_support.hpp"

namespace sks::game {
namespace {

TEST(WindowReplay, AReplayedScriptIsDrawnInARealWindow) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run through ctest, which starts Xvfb";
  test::TempDir dir;
  ReplayOptions window;
  window.input_path = test::demo_script_path();
  window.frames_dir = (dir / "window").string();
  window.every = 1000;
  window.speed = 8.0;
  ASSERT_EQ(run_replay(window), 0);
  ReplayOptions headless = window;
  headless.headless = true;
  headless.frames_dir = (dir / "headless").string();
  ASSERT_EQ(run_replay(headless), 0);

  const gfx::Rgba8Image shown = gfx::read_image_rgba8(dir / "window" / "frame_000524.png");
  const gfx::Rgba8Image reference = gfx::read_image_rgba8(dir / "headless" / "frame_000524.png");
  ASSERT_EQ(shown.width, 1280);
  ASSERT_EQ(shown.height, 720);
  EXPECT_LT(shown.pixel(380, 450)[0], 90) << "the house's left wall is ink";
  EXPECT_GT(shown.pixel(100, 100)[0], 230) << "paper";
  std::size_t differing = 0;
  for (std::size_t i = 0; i < shown.pixels.size(); i += 4) {
    const int d = std::abs(static_cast<int>(shown.pixels[i]) - static_cast<int>(reference.pixels[i]));
    differing += d > 48;
  }
  EXPECT_LT(differing, shown.pixels.size() / 4 / 200) << "window and headless frames agree within 0.5% of pixels";
}

}  // namespace
}  // namespace sks::game
