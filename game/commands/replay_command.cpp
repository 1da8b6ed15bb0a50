#include <cstdio>
#include <optional>
#include <stdexcept>

#include "engine/core/hex.hpp"
#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/frame_writer.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/session_input.hpp"
#include "game/session_view.hpp"
#include "game/track_playback.hpp"

namespace sks::game {

namespace {

void warn_about_damage(const SessionInput& input) {
  if (input.journal && input.journal->damage)
    std::fprintf(stderr, "warning: %s; replaying the intact part\n",
                 journal::describe_damage(*input.journal, input.path).c_str());
}

void print_summary(const char* how, std::uint32_t ticks, const FrameWriter& frames, Simulation& simulation) {
  std::printf("replayed %u ticks %s", ticks, how);
  if (frames.written() > 0) std::printf(", wrote %u frames to %s", frames.written(), frames.folder().c_str());
  std::printf(", final hash %s\n", hex64(simulation.world().state_hash().combined).c_str());
}

}  // namespace

int run_replay(const ReplayOptions& options) {
  if (!(options.speed > 0.0)) throw std::runtime_error("--speed must be positive");
  const SessionInput input = load_session_input(options.input_path, {options.max_hours});
  warn_about_damage(input);
  Simulation simulation = make_session_simulation(input);
  TrackPlayer player(simulation, input.track);
  FrameWriter frames(options.frames_dir, options.every);
  TrackPlayback playback{player, simulation, frames, [&](const gl::Api& api) { return make_session_view(input, api, options.style); }};
  playback.width = options.width;
  playback.height = options.height;
  playback.speed = options.speed;
  playback.samples = options.msaa;
  playback.gl = options.gl;
  const std::uint32_t ticks = player.tick_count();
  std::optional<PlaybackTiming> timing;
  if (!options.headless) timing = play_track_in_window(playback, "sketchstage replay: " + input.path);
  if (!timing) play_track_off_screen(playback);
  print_summary(timing ? "in a window" : "headless", simulation.next_tick(), frames, simulation);
  if (timing && timing->played_seconds > 0.0)
    std::printf("replay: played %u ticks in %.2f s, %.1f times real time, %.1f frames a second\n", ticks, timing->played_seconds,
                static_cast<double>(ticks) / tick_rate / timing->played_seconds, timing->frames_per_second());
  return 0;
}

}  // namespace sks::game
