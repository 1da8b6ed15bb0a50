#include "systems/dispatch/operator_dispatch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "components/automatic_layout.hpp"
#include "components/building.hpp"
#include "components/deformed_mesh.hpp"
#include "components/gesture.hpp"
#include "components/operator_command.hpp"
#include "components/presentation_camera.hpp"
#include "components/presentation_mode.hpp"
#include "components/scene_mesh.hpp"
#include "components/selected.hpp"
#include "components/stroke.hpp"
#include "components/viewpoint.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/keys.hpp"
#include "systems/camera/camera_system.hpp"
#include "systems/dispatch/building_operators.hpp"
#include "systems/layout/automatic_layout_system.hpp"
#include "systems/presentation/id_buffer.hpp"
#include "systems/presentation/screen_projection.hpp"

namespace sks::systems {

namespace {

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

std::optional<ecs::Entity> selected_building(const ecs::World& world) {
  const ecs::Pool<Selected>* pool = world.find_pool<Selected>();
  if (pool == nullptr || pool->size() == 0) return std::nullopt;
  return pool->entities().front();
}

// What the HUD says about the last stroke or key, and when it said it.
void give_feedback(const ecs::World& world, PresentationMode& mode, std::string text) {
  mode.feedback = std::move(text);
  mode.feedback_tick = static_cast<std::uint32_t>(world.tick());
}

void select(ecs::World& world, std::optional<ecs::Entity> building, std::uint32_t tick) {
  if (const std::optional<ecs::Entity> old = selected_building(world)) {
    if (building && *old == *building) return;
    world.remove<Selected>(*old);
  }
  if (building) world.emplace<Selected>(*building, Selected{tick});
}

std::string building_name(const ecs::World& world, ecs::Entity e) {
  const Building* b = world.find_read<Building>(e);
  return b == nullptr ? "?" : b->name;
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
    const std::uint32_t count = viewpoint_count(world);
    if (camera == nullptr || count == 0) return;
    start_camera_move(world, next ? camera->viewpoint + 1 : camera->viewpoint + count - 1);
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

void apply_keys(ecs::World& world, PresentationMode& mode) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr) return;
  for (const input::InputEvent& e : frame->events) {
    if (e.kind != input::EventKind::key_down) continue;
    const bool ctrl = (e.mods & input::key_mod::ctrl) != 0, shift = (e.mods & input::key_mod::shift) != 0;
    if (ctrl && e.key == 'Z' && !shift && mode.undone < mode.history.size()) {
      const AppliedOperator& op = mode.history[mode.history.size() - 1 - mode.undone];
      if (Building* b = world.find<Building>(op.building)) b->deformation = op.before;
      ++mode.undone;
      give_feedback(world, mode, "undone");
    } else if (ctrl && ((e.key == 'Z' && shift) || e.key == 'Y') && mode.undone > 0) {
      --mode.undone;
      const AppliedOperator& op = mode.history[mode.history.size() - 1 - mode.undone];
      if (Building* b = world.find<Building>(op.building)) b->deformation = op.after;
      give_feedback(world, mode, "redone");
    } else if (!ctrl && e.key == input::key::escape) {
      select(world, std::nullopt, 0);
      mode.state = PresentationState::viewing;
      give_feedback(world, mode, "nothing selected");
    } else if (!ctrl && e.key == 'L') {
      const AutomaticLayout* layout = world.read_singleton<AutomaticLayout>();
      if (layout != nullptr && layout->running()) {
        stop_automatic_layout(world);
        mode.state = selected_building(world) ? PresentationState::sketch : PresentationState::viewing;
        give_feedback(world, mode, "automatic layout stopped");
      } else {
        start_automatic_layout(world);
        mode.state = PresentationState::automatic_layout;
        give_feedback(world, mode, "automatic layout: moving occluders out of the way");
      }
    } else if (!ctrl && e.key == 'I' && selected_building(world)) {
      mode.state = mode.state == PresentationState::inflation ? PresentationState::sketch : PresentationState::inflation;
      give_feedback(world, mode, mode.state == PresentationState::inflation ? "inflation mode: stroke across the outline" : "sketch mode");
    }
  }
}

// The viewpoint the camera is at or moving to, by its name in the scene (or its number).
std::string viewpoint_name(const ecs::World& world) {
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  if (camera == nullptr) return {};
  const ecs::Pool<Viewpoint>* viewpoints = world.find_pool<Viewpoint>();
  for (std::uint32_t pos = 0; viewpoints != nullptr && pos < viewpoints->size(); ++pos) {
    const Viewpoint& v = viewpoints->read_at(pos);
    if (v.order == camera->viewpoint) return v.name.empty() ? "viewpoint " + std::to_string(v.order + 1) : v.name;
  }
  return {};
}

// A result stays on the HUD until the next stroke starts or for feedback_shown_ticks.
bool feedback_is_current(const ecs::World& world, const PresentationMode& mode) {
  if (mode.feedback.empty() || world.tick() >= std::uint64_t{mode.feedback_tick} + feedback_shown_ticks) return false;
  const ecs::Pool<Stroke>* strokes = world.find_pool<Stroke>();
  for (std::uint32_t pos = 0; strokes != nullptr && pos < strokes->size(); ++pos)
    if (!strokes->read_at(pos).finished) return false;
  return true;
}

}  // namespace

void dispatch_gestures(ecs::World& world) {
  if (world.read_singleton<PresentationMode>() == nullptr) world.singleton<PresentationMode>();
  PresentationMode& mode = world.singleton<PresentationMode>();
  apply_keys(world, mode);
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
    const AutomaticLayout* layout = world.read_singleton<AutomaticLayout>();
    if (layout == nullptr || !layout->running()) {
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
  Dispatch d{world, mode, static_cast<std::uint32_t>(world.tick()), std::nullopt, presentation::ScreenProjection(*camera)};
  for (const auto& [sequence, e] : waiting) {
    d.stroke(world.read<Stroke>(e), world.read<Gesture>(e));
    // Undo takes operators back, not strokes: a taken stroke has nothing left to do, and keeping
    // it would grow the World (and this scan) with every gesture of an hour-long talk.
    world.destroy(e);
    mode.strokes_done = sequence + 1;
    if (world.read_singleton<PresentationCamera>()->moving()) {
      mode.after_move = mode.state;
      mode.state = PresentationState::camera_move;
      break;  // later strokes wait for the move's end
    }
  }
}

void apply_operator_commands(ecs::World& world) {
  std::vector<std::pair<std::uint32_t, ecs::Entity>> commands;
  world.view<const OperatorCommand>().each([&](ecs::Entity e, const OperatorCommand& c) { commands.emplace_back(c.stroke_sequence, e); });
  if (commands.empty()) return;
  std::sort(commands.begin(), commands.end());
  PresentationMode& mode = world.singleton<PresentationMode>();
  for (const auto& [sequence, e] : commands) {
    const OperatorCommand c = world.read<OperatorCommand>(e);
    world.destroy(e);
    Building* b = world.find<Building>(c.building);
    if (b == nullptr) continue;
    mode.history.resize(mode.history.size() - mode.undone);  // a new operator drops what was undone
    mode.undone = 0;
    mode.history.push_back({c.building, b->deformation, c.deformation});
    b->deformation = c.deformation;
  }
}

std::string presentation_hud_line(const ecs::World& world) {
  const PresentationMode* mode = world.read_singleton<PresentationMode>();
  std::string line = mode == nullptr ? "viewing" : state_name(mode->state);
  if (const std::optional<ecs::Entity> b = selected_building(world)) line += ": " + building_name(world, *b);
  if (const std::string viewpoint = viewpoint_name(world); !viewpoint.empty()) line += " | at " + viewpoint;
  if (mode != nullptr && feedback_is_current(world, *mode)) line += " | " + mode->feedback;
  return line;
}

}  // namespace sks::systems
