#include <cstdio>
#include <stdexcept>

#include "engine/core/hex.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/platform/glfw_window.hpp"
#include "engine/platform/headless_context.hpp"
#include "engine/time/fixed_timestep.hpp"
#include "game/commands/commands.hpp"
#include "game/frame_writer.hpp"
#include "game/progress_bar.hpp"
#include "game/session.hpp"
#include "game/session_input.hpp"
#include "systems/render/stroke_renderer.hpp"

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
  render::StrokeRenderer renderer(context.gl());
  FrameWriter frames(options.frames_dir, options.every);
  Simulation simulation = make_session_simulation(input);
  TrackPlayer player(simulation, input.track);
  ProgressBar progress("replay");
  const std::uint32_t ticks = player.tick_count();
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    if (frames.wants(tick, ticks)) {
      renderer.render(simulation.world(), options.width, options.height);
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
  render::StrokeRenderer renderer(window.gl());
  FrameWriter frames(options.frames_dir, options.every);
  Simulation simulation = make_session_simulation(input);
  TrackPlayer player(simulation, input.track);
  FixedTimestep timestep(tick_rate);
  const std::uint32_t ticks = player.tick_count();
  std::uint64_t last_us = window.time_us();
  // Hold the last frame for a moment so the end of the session can be seen.
  const std::uint32_t hold_ticks = tick_rate;
  std::uint32_t held = 0;
  while (!window.should_close() && held < hold_ticks) {
    window.poll_events();
    const std::uint64_t now_us = window.time_us();
    const std::uint32_t due = timestep.advance(static_cast<double>(now_us - last_us) * 1e-6, options.speed);
    last_us = now_us;
    for (std::uint32_t i = 0; i < due; ++i) {
      if (player.finished()) {
        ++held;
        continue;
      }
      const std::uint32_t tick = player.step();
      if (frames.wants(tick, ticks)) {
        const platform::PixelSize size = window.framebuffer_size();
        renderer.render(simulation.world(), size.width, size.height);
        frames.write(tick, window.read_back_buffer());
      }
    }
    const platform::PixelSize size = window.framebuffer_size();
    renderer.render(simulation.world(), size.width, size.height);
    window.swap_buffers();
  }
  print_summary("in a window", simulation.next_tick(), frames, simulation);
  return 0;
}

}  // namespace

int run_replay(const ReplayOptions& options) {
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
    throw std::runtime_error("--size must be between 16x16 and 8192x8192");
  if (!(options.speed > 0.0)) throw std::runtime_error("--speed must be positive");
  const SessionInput input = load_session_input(options.input_path);
  warn_about_damage(input);
  return options.headless ? replay_headless(options, input) : replay_in_window(options, input);
}

}  // namespace sks::game
