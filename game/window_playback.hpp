#pragma once
// Plays a track into a simulation in a window at 60 ticks per second (scaled by `speed`), drawing
// between ticks, and holds the last frame a second so the end can be seen. Used by `replay` and
// by scripted presentations shown in a window. Returns when the track and the hold are over or
// the window is closed.

#include <cstdint>
#include <functional>

#include "engine/platform/glfw_window.hpp"
#include "engine/sim/track_player.hpp"
#include "systems/render/view.hpp"

namespace sks::game {

struct WindowPlayback {
  platform::GlfwWindow& window;
  TrackPlayer& player;
  Simulation& simulation;
  render::View& view;
  double speed = 1.0;
};

// After each tick: for frames and journals, never to change the World.
using PlayedTickObserver = std::function<void(std::uint32_t tick)>;

struct PlaybackTiming {
  std::uint32_t frames = 0;  // drawn and swapped
  double seconds = 0.0;      // of real time, the hold included
  double played_seconds = 0.0;  // of real time until the track's last tick
  double frames_per_second() const { return seconds > 0.0 ? frames / seconds : 0.0; }
};

PlaybackTiming play_in_window(const WindowPlayback& playback, const PlayedTickObserver& after_tick = {});

}  // namespace sks::game
