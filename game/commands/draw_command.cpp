#include <csignal>
#include <cstdio>
#include <optional>

#include "engine/input/input_gate.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/platform/glfw_window.hpp"
#include "engine/time/fixed_timestep.hpp"
#include "game/commands/commands.hpp"
#include "game/recording.hpp"
#include "game/session.hpp"
#include "game/user_data.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {

namespace {
// Ctrl+C in the terminal ends the session like closing the window: the journal is closed whole.
volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }
}  // namespace

int run_draw(const DrawOptions& options) {
  const std::filesystem::path journal_path = options.record_path ? std::filesystem::path(*options.record_path) : new_session_path();
  // The journal first: a bad path fails before a window opens.
  journal::JournalWriter writer(journal_path, make_journal_header("live", 0));
  platform::WindowOptions window_options;
  window_options.title = "sketchstage draw (Ctrl+Z undo, Ctrl+Shift+Z redo)";
  std::optional<platform::GlfwWindow> window;
  try {
    window.emplace(window_options);
  } catch (...) {
    // No window, no session: leave no empty journal behind.
    writer.close();
    std::filesystem::remove(journal_path);
    throw;
  }
  window->make_current();
  render::StrokeRenderer renderer(window->gl());

  input::InputGate gate;
  gate.attach_recorder(&writer);
  window->set_event_sink([&gate](const input::InputEvent& e) { gate.submit(e); });
  std::fprintf(stderr, "recording to %s\n", journal_path.c_str());

  Simulation simulation = make_drawing_simulation(0);
  FixedTimestep timestep(tick_rate);
  std::uint64_t last_us = window->time_us();
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  while (!window->should_close() && stop_requested == 0) {
    window->poll_events();
    const std::uint64_t now_us = window->time_us();
    const std::uint32_t due = timestep.advance(static_cast<double>(now_us - last_us) * 1e-6);
    last_us = now_us;
    for (std::uint32_t i = 0; i < due; ++i) {
      const std::uint32_t tick = simulation.next_tick();
      simulation.step(gate.take(tick));
      writer.end_tick(tick, simulation.world().state_hash());
    }
    const platform::PixelSize size = window->framebuffer_size();
    renderer.render(simulation.world(), size.width, size.height);
    window->swap_buffers();
  }
  // One last tick takes what arrived since the previous one (the last key, the close itself),
  // so the journal ends with everything the user did.
  window->poll_events();
  const std::uint32_t last_tick = simulation.next_tick();
  simulation.step(gate.take(last_tick));
  writer.end_tick(last_tick, simulation.world().state_hash());
  writer.close();
  std::printf("recorded %u ticks to %s (replay: sketchstage replay %s)\n", writer.ticks_written(), journal_path.c_str(),
              journal_path.c_str());
  return 0;
}

}  // namespace sks::game
