// `sketchstage gestures draw`: a gesture set from strokes drawn in a window, each class asked for
// in turn in the title bar; the session is recorded, so the same set can be trained again from
// the journal (`gestures train --data JOURNAL --classes ... --per-class N`).

#include <cstdio>
#include <stdexcept>

#include "engine/input/input_gate.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/platform/glfw_window.hpp"
#include "game/commands/commands.hpp"
#include "game/gesture_drawing.hpp"
#include "game/live_loop.hpp"
#include "game/recording.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/user_data.hpp"
#include "systems/recognition/gesture_set.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {

namespace {

std::string class_list(const GestureDrawingPlan& plan) {
  std::string out;
  for (const std::string& name : plan.classes) out += (out.empty() ? "" : ",") + name;
  return out;
}

// Trains and saves what the session drew; says what is missing. Returns the exit status.
int save_drawn_set(const GestureDrawingPlan& plan, const ecs::World& world, const std::string& out_path) {
  const std::vector<recognition::LabelledStroke> examples = label_drawn_strokes(plan, drawn_strokes(world));
  if (examples.empty()) {
    std::fprintf(stderr, "no gestures were drawn: %s not written\n", out_path.c_str());
    return 1;
  }
  const recognition::GestureSet set = recognition::train_gesture_set(examples);
  recognition::save_gesture_set(set, out_path);
  std::printf("trained %zu classes from %zu drawn strokes into %s\n", set.class_names.size(), examples.size(), out_path.c_str());
  if (examples.size() < plan.total())
    std::fprintf(stderr, "only %zu of the %zu strokes asked for were drawn: '%s' and after have fewer examples or none\n",
                 examples.size(), plan.total(), plan.classes[examples.size() / plan.per_class].c_str());
  return 0;
}

}  // namespace

int run_gestures_draw(const GesturesDrawOptions& options) {
  const GestureDrawingPlan plan = make_gesture_drawing_plan(options.classes, options.per_class);
  const std::filesystem::path journal_path = options.record_path ? std::filesystem::path(*options.record_path) : new_session_path();
  journal::JournalWriter writer(journal_path, make_journal_header("live", 0));
  platform::WindowOptions window_options;
  window_options.title = "sketchstage gestures: " + drawing_prompt(plan, 0);
  platform::GlfwWindow window = open_session_window(window_options, writer, journal_path);
  window.make_current();
  render::StrokeRenderer renderer(window.gl());
  input::InputGate gate;
  gate.attach_recorder(&writer);
  std::fprintf(stderr, "recording to %s\n%s\n", journal_path.c_str(), drawing_prompt(plan, 0).c_str());
  Simulation simulation = make_drawing_simulation(0);
  std::size_t drawn = 0;
  run_live_loop({window, gate, writer, simulation, renderer}, [&](std::uint32_t, std::span<const input::InputEvent>) {
    const std::size_t now = count_drawn_strokes(simulation.world());
    if (now == drawn) return;
    drawn = now;
    const std::string prompt = drawing_prompt(plan, drawn);
    window.set_title("sketchstage gestures: " + prompt);
    std::fprintf(stderr, "%s\n", prompt.c_str());
  });
  writer.close();
  std::printf("recorded %u ticks to %s (train again: sketchstage gestures train --data %s --classes %s --per-class %zu --out %s)\n",
              writer.ticks_written(), journal_path.c_str(), journal_path.c_str(), class_list(plan).c_str(), plan.per_class,
              options.out_path.c_str());
  return save_drawn_set(plan, simulation.world(), options.out_path);
}

}  // namespace sks::game
