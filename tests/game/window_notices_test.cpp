#include "game/window_notices.hpp"

#include <gtest/gtest.h>

namespace sks::game {
namespace {

TEST(WindowNotices, ANoticeShowsForAWhileThenGoes) {
  WindowNotices notices;
  notices.show("saved site.gltf");
  EXPECT_EQ(notices.line(1'000'000), "saved site.gltf");
  EXPECT_EQ(notices.line(1'000'000 + WindowNotices::shown_us - 1), "saved site.gltf");
  EXPECT_EQ(notices.line(1'000'000 + WindowNotices::shown_us), "");
}

TEST(WindowNotices, AKeptNoticeStaysUnderTheOthersUntilTheWindowCloses) {
  WindowNotices notices;
  notices.keep("recording stopped: disk full");
  EXPECT_EQ(notices.line(0), "recording stopped: disk full");
  notices.show("saved site.gltf");
  EXPECT_EQ(notices.line(10), "saved site.gltf");
  EXPECT_EQ(notices.line(10 + WindowNotices::shown_us), "recording stopped: disk full");
  EXPECT_EQ(notices.line(3'600'000'000ull), "recording stopped: disk full");
}

}  // namespace
}  // namespace sks::game
