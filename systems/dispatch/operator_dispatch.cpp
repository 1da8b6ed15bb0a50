#include "systems/dispatch/operator_dispatch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "components/building.hpp"
#include "components/deformed_mesh.hpp"
#include "components/gesture.hpp"
#include "components/operator_command.hpp"
#include "components/presentation_camera.hpp"
#include "components/scene_mesh.hpp"
#include "components/stroke.hpp"
#include "components/viewpoint.hpp"
#include "systems/dispatch/building_operators.hpp"
#include "systems/dispatch/presentation_state.hpp"
#include "systems/presentation/id_buffer.hpp"
#include "systems/presentation/screen_projection.hpp"

namespace sks::systems {

namespace {

using dispatch::building_name;
using dispatch::give_feedback;
using dispatch::select;
using dispatch::selected_building;

struct StrokeOnScreen {
  glm::dvec2 start{0.0}, end{0.0}, low{0.0}, high{0.0};  // low/high: the bounding box
  double length = 0.0;
};

StrokeOnScreen measure(const Stroke& s) {
  StrokeOnScreen m;
  m.start = m.low = m.high = glm::dvec2(s.points.front().position);
  m.end = glm::dvec2(s.points.back().position);
  for (std::size_t i = 1; i < s.points.size(); ++i) {
    const glm::dvec2 p(s.points[i].position), q(s.points[i - 1].position);
    m.low = glm::min(m.low, p);
    m.high = glm::max(m.high, p);
    m.length += std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y));
  }
  return m;
}

// A building's box on screen from its shown geometry.
struct BuildingOnScreen {
  glm::dvec2 low{std::numeric_limits<double>::infinity()}, high{-std::numeric_limits<double>::infinity()};
  double width() const { return high.x - low.x; }
  double height() const { return high.y - low.y; }
};

BuildingOnScreen on_screen(const ecs::World& world, ecs::Entity e, const presentation::ScreenProjection& projection) {
  BuildingOnScreen b;
  const DeformedMesh* shown = world.find_read<DeformedMesh>(e);
  const SceneMesh* rest = world.find_read<SceneMesh>(e);
  if (shown == nullptr && rest == nullptr) return b;
  const std::vector<glm::vec3> positions = shown != nullptr ? shown->positions : world_positions(*rest);
  for (const glm::vec3& p : positions)
    if (const auto s = projection.project(glm::dvec3(p))) {
      b.low = glm::min(b.low, s->pixel);
      b.high = glm::max(b.high, s->pixel);
    }
  return b;
}

// The building most of whose pixels lie inside the loop's box (a loop selects what it encloses).
std::optional<ecs::Entity> enclosed_building(const presentation::IdBuffer& ids, const StrokeOnScreen& loop, int scale) {
  std::vector<std::uint64_t> inside(ids.buildings().size(), 0);
  for (int y = static_cast<int>(loop.low.y) / scale; y <= static_cast<int>(loop.high.y) / scale; ++y)
    for (int x = static_cast<int>(loop.low.x) / scale; x <= static_cast<int>(loop.high.x) / scale; ++x) {
      const std::uint32_t id = ids.at(x, y);
      if (id != presentation::no_building) ++inside[id];
    }
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < inside.size(); ++i)
    if (inside[i] > 0 && 2 * inside[i] >= ids.buildings()[i].visible && (!best || inside[i] > inside[*best])) best = i;
  if (!best) return std::nullopt;
  return ids.buildings()[*best].entity;
}

struct Dispatch {
  ecs::World& world;
  PresentationMode& mode;
  std::uint32_t tick;
  std::optional<presentation::IdBuffer> ids;
  std::optional<presentation::ScreenProjection> projection;

  const presentation::IdBuffer& id_buffer() {
    if (!ids) ids.emplace(world);
    return *ids;
  }

  void command(ecs::Entity building, Operator op, const BuildingDeformation& d, std::uint32_t sequence, const char* what) {
    world.emplace<OperatorCommand>(world.create(), OperatorCommand{building, op, d, sequence});
    give_feedback(world, mode, std::string(what) + " " + building_name(world, building));
  }

  void tap(const StrokeOnScreen& s) {
    mode.last_gesture = "tap";
    mode.last_accepted = true;
    const std::optional<ecs::Entity> hit = id_buffer().building_at(s.start);
    select(world, hit, tick);
    mode.state = hit ? (mode.state == PresentationState::inflation ? PresentationState::inflation : PresentationState::sketch)
                     : PresentationState::viewing;
    give_feedback(world, mode, hit ? "selected " + building_name(world, *hit) : "nothing selected");
  }

  void deform(const Gesture& g, const StrokeOnScreen& s, std::uint32_t sequence) {
    const std::optional<ecs::Entity> b = selected_building(world);
    if (!b) {
      give_feedback(world, mode, "select a building first (tap it or draw a loop around it)");
      return;
    }
    const BuildingDeformation& d = world.read<Building>(*b).deformation;
    const BuildingOnScreen box = on_screen(world, *b, *projection);
    const double dx = std::fabs(s.end.x - s.start.x), dy = std::fabs(s.end.y - s.start.y);
    const double size = std::max(s.high.x - s.low.x, s.high.y - s.low.y);
    if (mode.state == PresentationState::inflation) {
      if (g.name != "left" && g.name != "right") {
        give_feedback(world, mode, "in inflation mode, stroke across the outline (I leaves it)");
        return;
      }
      const presentation::IdBuffer& buffer = id_buffer();
      const bool starts_inside = buffer.building_at(s.start) == b, ends_inside = buffer.building_at(s.end) == b;
      if (starts_inside == ends_inside) {
        give_feedback(world, mode, "stroke across the outline: from inside inflates, from outside deflates");
        return;
      }
      const double level = box.height() > 0.0 ? (box.high.y - 0.5 * (s.start.y + s.end.y)) / box.height() : 0.5;
      const double reach = box.width() > 0.0 ? dx / box.width() : 0.0;
      const bool inflate = starts_inside;
      command(*b, inflate ? Operator::inflate : Operator::deflate, dispatch::bump(d, level, reach, inflate), sequence,
              inflate ? "inflated" : "deflated");
      return;
    }
    if (g.name == "up" || g.name == "down")
      command(*b, g.name == "up" ? Operator::stretch : Operator::shrink, dispatch::stretch(d, dy, box.height(), g.name == "up"), sequence,
              g.name == "up" ? "stretched" : "shrank");
    else if (g.name == "left" || g.name == "right")
      command(*b, g.name == "right" ? Operator::bend_right : Operator::bend_left,
              dispatch::bend(d, dx, box.height(), projection->right(), g.name == "right"), sequence, "bent");
    else if (g.name == "circle_clockwise" || g.name == "circle_anticlockwise")
      command(*b, g.name == "circle_clockwise" ? Operator::twist_clockwise : Operator::twist_anticlockwise,
              dispatch::twist(d, size, box.width(), g.name == "circle_clockwise"), sequence, "twisted");
    else
      give_feedback(world, mode, g.name + ": nothing to do here");
  }

  void walk(bool next) {
    const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
    const ecs::Pool<Viewpoint>* viewpoints = world.find_pool<Viewpoint>();
    const std::uint32_t count = viewpoints == nullptr ? 0 : static_cast<std::uint32_t>(viewpoints->size());
    if (camera == nullptr || count == 0) return;
    dispatch::request_camera_move(world, next ? camera->viewpoint + 1 : camera->viewpoint + count - 1);
    give_feedback(world, mode, next ? "next viewpoint" : "previous viewpoint");
  }

  void stroke(const Stroke& s, const Gesture& g) {
    const StrokeOnScreen m = measure(s);
    if (m.length < tap_length) return tap(m);
    mode.last_gesture = g.name;
    mode.last_accepted = g.accepted;
    if (!g.accepted) {
      give_feedback(world, mode, "not a gesture (nearest: " + g.name + ")");
      return;
    }
    if (g.name == "next_viewpoint" || g.name == "previous_viewpoint") return walk(g.name == "next_viewpoint");
    const bool loop = g.name == "circle_clockwise" || g.name == "circle_anticlockwise";
    if (mode.state == PresentationState::viewing) {
      if (!loop) {
        give_feedback(world, mode, g.name + ": select a building first (tap it or draw a loop around it)");
        return;
      }
      const std::optional<ecs::Entity> enclosed = enclosed_building(id_buffer(), m, 4);
      select(world, enclosed, tick);
      if (enclosed) mode.state = PresentationState::sketch;
      give_feedback(world, mode, enclosed ? "selected " + building_name(world, *enclosed) : "the loop holds no building");
      return;
    }
    deform(g, m, s.sequence);
  }
};

}  // namespace

void dispatch_gestures(ecs::World& world) {
  PresentationMode& mode = dispatch::presentation_mode(world);
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  // A camera move, whatever started it, holds strokes back until it ends.
  if (camera != nullptr && camera->moving() && mode.state != PresentationState::camera_move) {
    mode.after_move = mode.state;
    mode.state = PresentationState::camera_move;
  }
  if (mode.state == PresentationState::camera_move) {
    if (camera != nullptr && camera->moving()) return;
    mode.state = mode.after_move;
  }
  if (mode.state == PresentationState::automatic_layout) {
    if (!dispatch::layout_will_run(world)) {
      mode.state = selected_building(world) ? PresentationState::sketch : PresentationState::viewing;
      give_feedback(world, mode, "automatic layout settled");
    }
  }
  std::vector<std::pair<std::uint32_t, ecs::Entity>> waiting;
  world.view<const Stroke, const Gesture>().each([&](ecs::Entity e, const Stroke& s, const Gesture&) {
    if (s.finished && s.sequence >= mode.strokes_done && !s.points.empty()) waiting.emplace_back(s.sequence, e);
  });
  if (waiting.empty() || camera == nullptr) return;
  std::sort(waiting.begin(), waiting.end());
  if (mode.state == PresentationState::design) {
    // Capture makes no strokes while a footprint is designed; one finished in the tick B was
    // pressed is dropped, not read as a gesture on the top view.
    for (const auto& [sequence, e] : waiting) world.destroy(e);
    mode.strokes_done = waiting.back().first + 1;
    return;
  }
  Dispatch d{world, mode, static_cast<std::uint32_t>(world.tick()), std::nullopt, presentation::ScreenProjection(*camera)};
  for (const auto& [sequence, e] : waiting) {
    d.stroke(world.read<Stroke>(e), world.read<Gesture>(e));
    // Undo takes operators back, not strokes: a taken stroke has nothing left to do, and keeping
    // it would grow the World (and this scan) with every gesture of an hour-long talk.
    world.destroy(e);
    mode.strokes_done = sequence + 1;
    if (dispatch::camera_move_requested(world)) {
      mode.after_move = mode.state;
      mode.state = PresentationState::camera_move;
      break;  // later strokes wait for the move's end
    }
  }
}

}  // namespace sks::systems
