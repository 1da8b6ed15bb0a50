// `sketchstage present SCENE`: the live presentation window. The pen (or the mouse) sketches the
// gestures, keys walk the viewpoints; every input is journaled, so the presentation replays, and
// `present --recover JOURNAL` goes on from one that ended without closing.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "engine/core/content_hash.hpp"
#include "engine/core/hex.hpp"
#include "engine/gltf/scene_files.hpp"
#include "engine/input/input_gate.hpp"
#include "engine/input/keys.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/platform/glfw_window.hpp"
#include "game/anti_aliasing.hpp"
#include "game/commands/commands.hpp"
#include "game/live_loop.hpp"
#include "game/presentation/presentation_session.hpp"
#include "game/presentation/scene/scene_notices.hpp"
#include "game/session_recovery.hpp"
#include "game/user_data.hpp"
#include "game/presentation/scene/building_settings.hpp"
#include "game/window_help.hpp"
#include "game/window_saves.hpp"
#include "systems/render/presentation_hud.hpp"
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

// What a save keeps of the presentation: each building's settings as they would be written, and
// each designed building's extras and shape.
std::string presented_state(const PresentationScene& scene) {
  std::string state;
  for (const SceneBuilding& b : scene.buildings) state += building_settings_json(b.extras_json, b.building.importance, b.building.deformation);
  for (const DesignedBuilding& d : scene.designed) {
    const std::vector<glm::vec3>& p = d.mesh.positions;
    const std::span<const std::uint8_t> shape(reinterpret_cast<const std::uint8_t*>(p.data()), p.size() * sizeof(glm::vec3));
    state += d.mesh.extras_json + hex64(content_hash(shape));
  }
  return state;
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

// The session's journal and its state: a new presentation of the scene, or one recovered from
// the journal of one that ended without closing, going on in a copy of that journal.
struct PresentationStart {
  std::filesystem::path scene_path;
  PresentationScene scene;
  std::filesystem::path journal_path;
  std::optional<journal::JournalWriter> writer;
  std::optional<Simulation> simulation;
  std::uint32_t recovered_ticks = 0;
};

void start_new(PresentationStart& p, const PresentOptions& options) {
  p.scene_path = options.scene_path;
  p.scene = load_presentation_scene(p.scene_path);
  if (options.viewpoint >= std::max<std::size_t>(p.scene.viewpoints.size(), 1))
    throw std::runtime_error(options.scene_path + ": --viewpoint " + std::to_string(options.viewpoint) + ": the scene has " +
                             std::to_string(p.scene.viewpoints.size()) + " viewpoints");
  p.journal_path = options.record_path ? std::filesystem::path(*options.record_path) : new_session_path("present");
  p.writer.emplace(p.journal_path, presentation_journal_header(p.scene_path, 0));
  p.simulation.emplace(make_presentation_simulation(0, p.scene, presentation_gesture_set_text()));
}

void start_recovered(PresentationStart& p, const PresentOptions& options) {
  RecoveredSession recovered = recover_on_terminal(recover_presentation, *options.recover_path);
  p.scene_path = recovered.header.scene;
  p.scene = load_presentation_scene(p.scene_path);
  p.journal_path = copy_for_continuing(*options.recover_path, recovered.intact_bytes);
  p.writer.emplace(p.journal_path, journal::ContinuedJournal{recovered.ticks});
  p.recovered_ticks = recovered.ticks;
  p.simulation.emplace(std::move(recovered.simulation));
}

}  // namespace

int run_present_window(const PresentOptions& options) {
  if (options.save_path) gltf::check_save_target(*options.save_path);
  PresentationStart p;
  if (options.recover_path) start_recovered(p, options);
  else start_new(p, options);
  platform::WindowOptions window_options;
  window_options.title = "sketchstage present: " + p.scene_path.filename().string() +
                         " (Left/Right viewpoints, I inflate, L layout, Ctrl+Z undo, Ctrl+S save)";
  window_options.width = options.width;
  window_options.height = options.height;
  set_window_samples(window_options, options.msaa);
  platform::GlfwWindow window = open_session_window(window_options, *p.writer, p.journal_path);
  window.make_current();
  render::PresentationView view(window.gl());
  view.set_initial_style(options.style);
  input::InputGate gate;
  gate.attach_recorder(&*p.writer);
  std::fprintf(stderr, "recording to %s%s\n", p.journal_path.c_str(),
               p.recovered_ticks > 0 ? (" (going on after " + std::to_string(p.recovered_ticks) + " recovered ticks)").c_str() : "");
  if (!options.recover_path) start_at_viewpoint(gate, options.viewpoint);
  Simulation& simulation = *p.simulation;
  PresentOptions saving = options;
  saving.scene_path = p.scene_path.string();
  WindowNotices notices;
  const std::vector<std::string> scene_said = print_scene_warnings(p.scene, p.scene_path.string());
  if (!scene_said.empty()) notices.show(scene_said.front().substr(p.scene_path.string().size() + 2));  // the title names the file
  WindowSaves saves(save_target(saving),
                    {[&](const std::filesystem::path& to) { save_presentation_scene(presented_scene(p.scene, simulation.world()), p.scene_path, to); },
                     [&] { return presented_state(presented_scene(p.scene, simulation.world())); },
                     [](const std::filesystem::path& to) { gltf::check_save_target(to); }},
                    notices);
  LiveSession session{window, gate, *p.writer, simulation, view};
  session.notices = &notices;
  session.frame_delay_ms = options.frame_delay_ms;
  session.help = presentation_help();
  run_live_loop(session, [&](std::uint32_t, std::span<const input::InputEvent> events) {
    for (const input::InputEvent& e : events)
      if (is_save_key(e)) saves.save();
  });
  p.writer->close();
  saves.keep_unsaved(unsaved_path(p.journal_path, p.scene_path.extension().string()), "present");
  std::printf("present: recorded %u ticks to %s (replay: sketchstage replay %s; after a crash: sketchstage present --recover %s)\n",
              p.writer->ticks_written(), p.journal_path.c_str(), p.journal_path.c_str(), p.journal_path.c_str());
  return 0;
}

int run_present_recovered_headless(const PresentOptions& options) {
  if (!options.save_path) throw std::runtime_error("--recover --headless needs --save OUT.gltf: where the recovered presentation goes");
  gltf::check_save_target(*options.save_path);
  RecoveredSession recovered = recover_on_terminal(recover_presentation, *options.recover_path);
  const std::filesystem::path scene_path = recovered.header.scene;
  save_presentation_scene(presented_scene(load_presentation_scene(scene_path), recovered.simulation.world()), scene_path,
                          *options.save_path);
  std::printf("present: recovered %u ticks, %s, final hash %s; saved %s\n", recovered.ticks,
              render::presentation_hud_line(recovered.simulation.world()).c_str(),
              hex64(recovered.simulation.world().state_hash().combined).c_str(), options.save_path->c_str());
  return 0;
}

}  // namespace sks::game
