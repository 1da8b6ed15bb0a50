// `sketchstage present SCENE`: the live presentation window. The pen (or the mouse) sketches the
// gestures, keys walk the viewpoints; every input is journaled, so the presentation replays.

#include <cstdio>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>

#include "engine/input/input_gate.hpp"
#include "engine/input/keys.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/platform/glfw_window.hpp"
#include "game/commands/commands.hpp"
#include "game/live_loop.hpp"
#include "game/presentation_session.hpp"
#include "game/user_data.hpp"
#include "systems/render/presentation_view.hpp"

namespace sks::game {

namespace {

// Where Ctrl+S writes: --save, or a copy beside the scene. Never the scene itself unless asked:
// the journal names the scene by its content, and a changed scene would no longer replay it.
std::filesystem::path save_target(const PresentOptions& options) {
  if (options.save_path) return *options.save_path;
  std::filesystem::path target = options.scene_path;
  target.replace_filename(target.stem().string() + "-presented" + target.extension().string());
  return target;
}

bool is_save_key(const input::InputEvent& e) {
  return e.kind == input::EventKind::key_down && e.key == 'S' && (e.mods & input::key_mod::ctrl) != 0;
}

// A failed save is reported and the presentation goes on: its journal still holds everything.
void save_quietly(const PresentationScene& loaded, const ecs::World& world, const PresentOptions& options) {
  const std::filesystem::path target = save_target(options);
  try {
    save_presentation_scene(presented_scene(loaded, world), options.scene_path, target);
    std::fprintf(stderr, "saved %s\n", target.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not saved: %s\n", e.what());
  }
}

// The starting viewpoint is input like any other: that many presses of Right on the first tick,
// recorded, so the replay starts where the presenter did.
void start_at_viewpoint(input::InputGate& gate, std::uint32_t viewpoint) {
  for (std::uint32_t i = 0; i < viewpoint; ++i)
    for (const input::EventKind kind : {input::EventKind::key_down, input::EventKind::key_up}) {
      input::InputEvent e;
      e.kind = kind;
      e.key = input::key::right;
      gate.submit(e);
    }
}

}  // namespace

int run_present_window(const PresentOptions& options) {
  const PresentationScene scene = load_presentation_scene(options.scene_path);
  if (options.viewpoint >= std::max<std::size_t>(scene.viewpoints.size(), 1))
    throw std::runtime_error(options.scene_path + ": --viewpoint " + std::to_string(options.viewpoint) + ": the scene has " +
                             std::to_string(scene.viewpoints.size()) + " viewpoints");
  const std::filesystem::path journal_path = options.record_path ? std::filesystem::path(*options.record_path) : new_session_path("present");
  journal::JournalWriter writer(journal_path, presentation_journal_header(options.scene_path, 0));
  platform::WindowOptions window_options;
  window_options.title = "sketchstage present: " + std::filesystem::path(options.scene_path).filename().string() +
                         " (Left/Right viewpoints, I inflate, L layout, Ctrl+Z undo, Ctrl+S save)";
  window_options.width = options.width;
  window_options.height = options.height;
  platform::GlfwWindow window = open_session_window(window_options, writer, journal_path);
  window.make_current();
  render::PresentationView view(window.gl());
  input::InputGate gate;
  gate.attach_recorder(&writer);
  std::fprintf(stderr, "recording to %s\n", journal_path.c_str());
  Simulation simulation = make_presentation_simulation(0, scene, presentation_gesture_set_text());
  start_at_viewpoint(gate, options.viewpoint);
  run_live_loop({window, gate, writer, simulation, view}, [&](std::uint32_t, std::span<const input::InputEvent> events) {
    for (const input::InputEvent& e : events)
      if (is_save_key(e)) save_quietly(scene, simulation.world(), options);
  });
  writer.close();
  std::printf("present: recorded %u ticks to %s (replay: sketchstage replay %s)\n", writer.ticks_written(), journal_path.c_str(),
              journal_path.c_str());
  return 0;
}

}  // namespace sks::game
