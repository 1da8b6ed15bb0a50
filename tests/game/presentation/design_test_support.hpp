#pragma once
// The presentation's design mode in tests (issue 20): the demo site, scripts that enter design
// mode, shape a footprint with pen strokes (with pressure, as a tablet sends them), raise it, and
// measure what was raised.

#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "components/building.hpp"
#include "components/drawn_building.hpp"
#include "components/presentation_mode.hpp"
#include "components/scene_mesh.hpp"
#include "systems/camera/camera_system.hpp"
#include "tests/game/presentation_test_support.hpp"

namespace sks::test {

inline Simulation demo() { return demo_presentation(); }

inline PresentationState state_of(const Simulation& s) { return s.world().read_singleton<PresentationMode>()->state; }

inline std::size_t buildings_in(const Simulation& s) { return s.world().find_pool<Building>()->size(); }

// Into design mode, and waits for the camera to arrive at the top view.
inline void enter_design(Simulation& s) {
  Script script(s);
  script.key("B");
  script.wait(static_cast<int>(systems::camera_move_ticks) + 5);
  play(s, script.done());
}

// A pen stroke with pressure, one sample a tick, as a tablet sends it.
inline void pen_stroke(Script& script, glm::dvec2 from, glm::dvec2 to, int samples = 20) {
  for (int i = 0; i <= samples; ++i) {
    const glm::dvec2 p = from + (to - from) * (static_cast<double>(i) / samples);
    script.text += "at " + std::to_string(script.tick++) + " pen " + (i == 0 ? "down " : "move ") + std::to_string(p.x) + " " +
                   std::to_string(p.y) + " pressure 0.8\n";
  }
  script.text += "at " + std::to_string(script.tick++) + " pen up " + std::to_string(to.x) + " " + std::to_string(to.y) + "\n";
  script.tick += 3;
}

// The square metres of a mesh's triangles that face straight up: a raised building's roof.
inline double roof_area(const SceneMesh& mesh) {
  double roof = 0.0;
  const std::vector<glm::vec3> at = world_positions(mesh);
  const MeshShape& shape = mesh.geometry();
  for (std::size_t t = 0; t + 2 < shape.indices.size(); t += 3) {
    const glm::dvec3 p(at[shape.indices[t]]), q(at[shape.indices[t + 1]]), r(at[shape.indices[t + 2]]);
    const glm::dvec3 n = glm::cross(q - p, r - p);
    if (n.y > 0.0 && std::fabs(n.y) > 0.99 * glm::length(n)) roof += 0.5 * n.y;
  }
  return roof;
}

// In design mode, an oval placed at the canvas' centre grown by a branch to the north.
inline void design_a_footprint(Simulation& s) {
  enter_design(s);
  Script shape(s);
  shape.tap({640, 360});
  pen_stroke(shape, {650, 360}, {650, 180});
  play(s, shape.done());
}

}  // namespace sks::test
