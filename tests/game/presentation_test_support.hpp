#pragma once
// Presentations for the tests: the demo site and the shipped gesture set, scripts of pen strokes
// and keys written against what is on screen, and a scripted presentation recorded to a journal as
// the live loop records it (each tick closed by its state hash).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

#include "engine/input/script.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/sim/verify.hpp"
#include "game/presentation/presentation_session.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/session_input.hpp"
#include "systems/presentation/id_buffer.hpp"

namespace sks::test {

inline std::string shipped_gestures() { return game::presentation_gesture_set_text(); }

inline std::filesystem::path demo_site_path() { return std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf"; }

inline Simulation demo_presentation() {
  return game::make_presentation_simulation(0, game::load_presentation_scene(demo_site_path()), shipped_gestures());
}

// The most visible building from the camera, with its visible pixels' box on the canvas; with
// `min_top`, only among those whose box starts that far below the canvas' top edge (their tops
// on screen).
struct Target {
  ecs::Entity entity;
  glm::dvec2 low{1e9}, high{-1e9};
  std::size_t visible = 0;
  glm::dvec2 centre() const { return 0.5 * (low + high); }
};

inline Target most_visible(const ecs::World& world, double min_top = 0.0) {
  const presentation::IdBuffer ids(world);
  std::vector<Target> targets;
  for (const auto& b : ids.buildings()) targets.push_back({b.entity, glm::dvec2(1e9), glm::dvec2(-1e9), b.visible});
  for (int y = 0; y < ids.height(); ++y)
    for (int x = 0; x < ids.width(); ++x)
      if (ids.at(x, y) < targets.size()) {
        Target& t = targets[ids.at(x, y)];
        t.low = glm::min(t.low, glm::dvec2(4 * x + 2, 4 * y + 2));
        t.high = glm::max(t.high, glm::dvec2(4 * x + 2, 4 * y + 2));
      }
  Target best;
  for (const Target& t : targets)
    if (t.low.y >= min_top && t.visible > best.visible) best = t;
  return best;
}

// Script lines of a pen stroke through `points`, one sample per tick from `tick`.
class Script {
 public:
  // Events from a little after the simulation's next tick on.
  explicit Script(const Simulation& s) : tick(static_cast<int>(s.next_tick()) + 5) {}

  std::string text;
  int tick;

  void stroke(const std::vector<glm::dvec2>& points) {
    for (std::size_t i = 0; i < points.size(); ++i)
      text += "at " + std::to_string(tick++) + " pen " + (i == 0 ? "down " : "move ") + std::to_string(points[i].x) + " " +
              std::to_string(points[i].y) + "\n";
    text += "at " + std::to_string(tick++) + " pen up " + std::to_string(points.back().x) + " " + std::to_string(points.back().y) + "\n";
    tick += 3;
  }
  void line(glm::dvec2 from, glm::dvec2 to, int samples = 14) {
    std::vector<glm::dvec2> p;
    for (int i = 0; i <= samples; ++i) p.push_back(from + (to - from) * (static_cast<double>(i) / samples));
    stroke(p);
  }
  void tap(glm::dvec2 at) { stroke({at, at + glm::dvec2(1, 1)}); }
  void circle(glm::dvec2 centre, double radius, bool clockwise) {
    std::vector<glm::dvec2> p;
    for (int i = 0; i <= 36; ++i) {
      const double a = -1.5708 + (clockwise ? 1 : -1) * 6.2832 * i / 36.0;  // from the top, y down
      p.push_back(centre + radius * glm::dvec2(std::cos(a), std::sin(a)));
    }
    stroke(p);
  }
  void key(const std::string& name) { text += "at " + std::to_string(tick++) + " key " + name + "\n"; }
  void wait(int ticks) { tick += ticks; }
  std::string done() const { return text + "at " + std::to_string(tick + 120) + " end\n"; }
};

inline void play(Simulation& s, const std::string& script) {
  const input::InputTrack track = input::parse_script(script, "presentation.txt", game::tick_rate);
  TrackPlayer player(s, track);
  while (!player.finished()) player.step();
}


// Plays `script` on `simulation`, a presentation of `scene_path`, recording it to `journal_path`.
inline void record_presentation(Simulation& simulation, const std::filesystem::path& scene_path, const std::string& script,
                                const std::filesystem::path& journal_path) {
  journal::JournalWriter writer(journal_path, game::presentation_journal_header(scene_path, 0));
  const input::InputTrack track = input::parse_script(script, "presentation.txt", game::tick_rate);
  TrackPlayer player(simulation, track);
  player.attach_recorder(&writer);
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    writer.end_tick(tick, simulation.world().state_hash());
  }
  writer.close();
}

// Replays the journal at `journal_path` from its own header and checks every tick's hash.
inline void expect_verifies(const std::filesystem::path& journal_path) {
  const game::SessionInput input = game::load_session_input(journal_path.string());
  ASSERT_TRUE(input.journal.has_value());
  Simulation replay = game::make_session_simulation(input);
  const VerifyReport report = verify_journal(*input.journal, replay);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  EXPECT_EQ(report.ticks_verified, input.journal->tick_count());
}

// The scene's building of that name, or null.
inline const game::SceneBuilding* building_named(const game::PresentationScene& scene, const std::string& name) {
  for (const game::SceneBuilding& b : scene.buildings)
    if (b.building.name == name) return &b;
  return nullptr;
}

}  // namespace sks::test
