#include <cstdio>
#include <stdexcept>

#include "engine/core/hex.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/platform/glfw_window.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/commands/commands.hpp"
#include "game/frame_writer.hpp"
#include "game/progress_bar.hpp"
#include "game/session.hpp"
#include "game/session_input.hpp"
#include "game/session_view.hpp"
#include "game/window_playback.hpp"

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

int replay_headless(const ReplayOptions& options, const SessionInput& input) {
  platform::HeadlessContext context({options.width, options.height});
  context.make_current();
  const std::unique_ptr<render::View> view = make_session_view(input, context.gl());
  FrameWriter frames(options.frames_dir, options.every);
  Simulation simulation = make_session_simulation(input);
  TrackPlayer player(simulation, input.track);
  ProgressBar progress("replay");
  const std::uint32_t ticks = player.tick_count();
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    if (frames.wants(tick, ticks)) {
      view->draw(simulation.world(), options.width, options.height, 1.0);
      frames.write(tick, context.read_pixels());
    }
    progress.update(tick + 1, ticks);
  }
  print_summary("headless", ticks, frames, simulation);
  return 0;
}

int replay_in_window(const ReplayOptions& options, const SessionInput& input) {
  platform::WindowOptions window_options;
  window_options.title = "sketchstage replay: " + input.path;
  window_options.width = options.width;
  window_options.height = options.height;
  platform::GlfwWindow window(window_options);
  window.make_current();
  const std::unique_ptr<render::View> view = make_session_view(input, window.gl());
  FrameWriter frames(options.frames_dir, options.every);
  Simulation simulation = make_session_simulation(input);
  TrackPlayer player(simulation, input.track);
  const std::uint32_t ticks = player.tick_count();
  const PlaybackTiming timing = play_in_window({window, player, simulation, *view, options.speed}, [&](std::uint32_t tick) {
    if (!frames.wants(tick, ticks)) return;
    const platform::PixelSize size = window.framebuffer_size();
    view->draw(simulation.world(), size.width, size.height, 1.0);
    frames.write(tick, window.read_back_buffer());
  });
  print_summary("in a window", simulation.next_tick(), frames, simulation);
  if (timing.played_seconds > 0.0)
    std::printf("replay: played %u ticks in %.2f s, %.1f times real time, %.1f frames a second\n", ticks, timing.played_seconds,
                static_cast<double>(ticks) / tick_rate / timing.played_seconds, timing.frames_per_second());
  return 0;
}

}  // namespace

int run_replay(const ReplayOptions& options) {
  if (!(options.speed > 0.0)) throw std::runtime_error("--speed must be positive");
  const SessionInput input = load_session_input(options.input_path);
  warn_about_damage(input);
  return options.headless ? replay_headless(options, input) : replay_in_window(options, input);
}

}  // namespace sks::game
