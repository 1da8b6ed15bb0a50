#include <filesystem>

#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "engine/gfx/image_io.hpp"
#include "game/commands/commands.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/game_test_support.hpp"

namespace sks::game {
namespace {

bool is_ink(const std::uint8_t* px) { return px[0] < 90 && px[1] < 90 && px[2] < 90; }
bool is_paper(const std::uint8_t* px) { return px[0] > 230 && px[1] > 230 && px[2] > 220; }

ReplayOptions headless_options(const std::filesystem::path& frames) {
  ReplayOptions o;
  o.input_path = test::demo_script_path();
  o.headless = true;
  o.frames_dir = frames.string();
  o.every = 100;
  return o;
}

TEST(HeadlessReplay, RendersTheSamePngsTwice) {
  test::TempDir dir;
  ASSERT_EQ(run_replay(headless_options(dir / "a")), 0);
  ASSERT_EQ(run_replay(headless_options(dir / "b")), 0);
  std::size_t frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "a")) {
    const auto twin = dir / "b" / entry.path().filename();
    ASSERT_TRUE(std::filesystem::exists(twin)) << twin;
    EXPECT_EQ(read_whole_file(entry.path()), read_whole_file(twin)) << entry.path().filename();
    ++frames;
  }
  EXPECT_EQ(frames, 7u) << "ticks 0, 100, ..., 500 and the last one";
}

TEST(HeadlessReplay, TheLastFrameShowsTheDrawing) {
  test::TempDir dir;
  ASSERT_EQ(run_replay(headless_options(dir / "f")), 0);
  const gfx::Rgba8Image image = gfx::read_image_rgba8(dir / "f" / "frame_000524.png");
  ASSERT_EQ(image.width, 1280);
  ASSERT_EQ(image.height, 720);
  EXPECT_TRUE(is_ink(image.pixel(380, 450))) << "the house's left wall";
  EXPECT_TRUE(is_ink(image.pixel(860 - 55, 200))) << "the sun's rim";
  EXPECT_TRUE(is_paper(image.pixel(100, 100)));
  EXPECT_TRUE(is_paper(image.pixel(200, 640))) << "the scribble was erased";
  EXPECT_TRUE(is_paper(image.pixel(490, 420))) << "inside the house";
}

TEST(HeadlessReplay, FrameSizeScalesTheCanvas) {
  test::TempDir dir;
  ReplayOptions o = headless_options(dir / "small");
  o.width = 640;
  o.height = 360;
  o.every = 1000;
  ASSERT_EQ(run_replay(o), 0);
  const gfx::Rgba8Image image = gfx::read_image_rgba8(dir / "small" / "frame_000524.png");
  ASSERT_EQ(image.width, 640);
  EXPECT_TRUE(is_ink(image.pixel(190, 225)));
  EXPECT_TRUE(is_paper(image.pixel(50, 50)));
}

}  // namespace
}  // namespace sks::game
