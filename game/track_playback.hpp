#pragma once
// A recorded or scripted track played into its simulation, alike for `replay`, `present --script`
// and `studio --script`: in a window at 60 ticks a second (times `speed`), or off-screen as fast
// as it goes with a progress bar. Either way each tick is handed to `after_tick` (to journal it)
// and frames are written where asked; off-screen, GL is started only for frames.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "engine/gfx/gl.hpp"
#include "engine/platform/headless_context.hpp"
#include "engine/sim/track_player.hpp"
#include "game/frame_writer.hpp"
#include "game/window_playback.hpp"
#include "systems/render/view.hpp"

namespace sks::game {

struct TrackPlayback {
  TrackPlayer& player;
  Simulation& simulation;
  FrameWriter& frames;
  std::function<std::unique_ptr<render::View>(const gl::Api&)> make_view;
  std::function<void(std::uint32_t tick)> after_tick = {};
  const char* what = "replay";  // the command: its progress bar and its messages
  int width = 1280;
  int height = 720;
  double speed = 1.0;
  int samples = 0;  // --msaa: anti-aliasing in the window and off-screen (game/anti_aliasing.hpp)
  platform::HeadlessGl gl = platform::HeadlessGl::automatic;  // --gl: how frames are drawn off-screen
};

// Nothing when no window can open: nothing has been played then, and one line on stderr said
// that `what` plays off-screen instead (as with --headless).
std::optional<PlaybackTiming> play_track_in_window(const TrackPlayback& playback, const std::string& title);

void play_track_off_screen(const TrackPlayback& playback);

// In a window unless `headless` or no window can open, else off-screen. True when in a window.
bool play_track(const TrackPlayback& playback, bool headless, const std::string& title);

}  // namespace sks::game
