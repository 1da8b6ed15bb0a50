#include <cstdio>

#include "engine/input/input_gate.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/platform/glfw_window.hpp"
#include "game/commands/commands.hpp"
#include "game/live_loop.hpp"
#include "game/recording.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/user_data.hpp"
#include "game/window_help.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {

int run_draw(const DrawOptions& options) {
  const std::filesystem::path journal_path = options.record_path ? std::filesystem::path(*options.record_path) : new_session_path();
  // The journal first: a bad path fails before a window opens.
  journal::JournalWriter writer(journal_path, make_journal_header("live", 0));
  platform::WindowOptions window_options;
  window_options.title = "sketchstage draw (Ctrl+Z undo, Ctrl+Shift+Z redo)";
  platform::GlfwWindow window = open_session_window(window_options, writer, journal_path);
  window.make_current();
  render::StrokeRenderer renderer(window.gl());
  input::InputGate gate;
  gate.attach_recorder(&writer);
  std::fprintf(stderr, "recording to %s\n", journal_path.c_str());
  Simulation simulation = make_drawing_simulation(0);
  LiveSession session{window, gate, writer, simulation, renderer};
  session.frame_delay_ms = options.frame_delay_ms;
  session.help = drawing_help();
  run_live_loop(session);
  writer.close();
  std::printf("recorded %u ticks to %s (replay: sketchstage replay %s)\n", writer.ticks_written(), journal_path.c_str(),
              journal_path.c_str());
  return 0;
}

}  // namespace sks::game
