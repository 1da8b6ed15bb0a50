// Playback in a real window (Xvfb under ctest) keeps the speed it is asked for: at 16 times real
// time, 16 ticks and more a frame, never capped to a count of catch-up ticks.

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "engine/input/script.hpp"
#include "engine/platform/glfw_window.hpp"
#include "engine/sim/track_player.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/window_playback.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {
namespace {

TEST(WindowPlayback, SixteenTimesRealTimeIsSixteenTimesRealTime) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run through ctest, which starts Xvfb";
  const input::InputTrack track =
      input::load_script(std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scripts/presentation_walkthrough.txt", tick_rate);
  platform::GlfwWindow window;
  window.make_current();
  render::StrokeRenderer view(window.gl());
  Simulation simulation = make_drawing_simulation(0);
  TrackPlayer player(simulation, track);
  const PlaybackTiming timing = play_in_window({window, player, simulation, view, 16.0});
  ASSERT_GT(timing.played_seconds, 0.0);
  const double speed = static_cast<double>(track.tick_count) / tick_rate / timing.played_seconds;
  std::printf("played %u ticks in %.2f s: %.1f times real time, %.1f frames a second\n", track.tick_count, timing.played_seconds,
              speed, timing.frames_per_second());
  EXPECT_NEAR(speed, 16.0, 1.6);
}

}  // namespace
}  // namespace sks::game
