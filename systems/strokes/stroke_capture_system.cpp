#include "systems/strokes/stroke_capture_system.hpp"

#include <atomic>
#include <vector>

#include <glm/geometric.hpp>

#include "components/edit_history.hpp"
#include "components/ground_design.hpp"
#include "components/stroke.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/pen_phase.hpp"
#include "engine/input/quantize.hpp"
#include "systems/history/edit_history_ops.hpp"
#include "systems/strokes/stroke_geometry.hpp"

namespace sks::systems {

namespace {

using input::EventKind;
using input::InputEvent;

using input::PenPhase;

std::atomic<std::uint64_t> strokes_looked_at{0};

struct Sample {
  PenPhase phase = PenPhase::none;
  bool eraser = false;
  StrokePoint point;
};

// Pen and left-mouse events become one kind of sample; everything else is ignored here.
Sample to_sample(const InputEvent& e) {
  Sample s;
  s.phase = input::pen_phase(e);
  s.eraser = input::uses_eraser(e);
  s.point.position = input::pen_position(e);
  s.point.tilt = {input::tilt_degrees(e.tilt_x), input::tilt_degrees(e.tilt_y)};
  s.point.time_us = e.time_us;
  s.point.pressure = input::is_pen(e.kind) ? input::pressure_unit(e.pressure) : input::mouse_pressure;
  return s;
}

bool drawing(const StrokeCapture& capture) { return !capture.active.is_null(); }

// Looks read-only and changes only the strokes it hits: mutable access marks a value for the
// state hash to read again, and marking every stroke of the drawing at every eraser sample made
// a tick's cost grow with everything ever drawn.
// A stroke whose box, widened by the eraser and the widest the stroke draws, misses the eraser is
// passed without a look at its points: the cost of an eraser sample is the strokes near it.
void erase_at(ecs::World& world, StrokeCapture& capture, glm::vec2 at) {
  std::vector<ecs::Entity> hit;
  world.view<const Stroke>().each([&](ecs::Entity e, const Stroke& stroke) {
    if (stroke.hidden || stroke.kind != StrokeKind::ink) return;
    const float reach = eraser_radius + 0.5f * stroke.width;
    if (at.x < stroke.low.x - reach || at.x > stroke.high.x + reach || at.y < stroke.low.y - reach || at.y > stroke.high.y + reach) return;
    strokes_looked_at.fetch_add(1, std::memory_order_relaxed);
    if (disc_touches_stroke(stroke, at, eraser_radius)) hit.push_back(e);
  });
  for (const ecs::Entity e : hit) {
    world.get<Stroke>(e).hidden = true;
    capture.erased.push_back(e);
  }
}

void begin(ecs::World& world, StrokeCapture& capture, const Sample& s) {
  capture.kind = s.eraser ? StrokeKind::eraser : StrokeKind::ink;
  capture.erased.clear();
  const ecs::Entity e = world.create();
  Stroke& stroke = world.emplace<Stroke>(e);
  stroke.kind = capture.kind;
  stroke.sequence = capture.next_sequence++;
  add_point(stroke, s.point);
  capture.active = e;
  if (capture.kind == StrokeKind::eraser) erase_at(world, capture, s.point.position);
}

void extend(ecs::World& world, StrokeCapture& capture, const Sample& s) {
  Stroke& stroke = world.get<Stroke>(capture.active);
  const glm::vec2 last = stroke.points.back().position;
  if (glm::length(s.point.position - last) < min_sample_spacing) {
    stroke.points.back().pressure = s.point.pressure;
    return;
  }
  add_point(stroke, s.point);
  if (capture.kind == StrokeKind::eraser) {
    // A fast eraser moves more than its size between samples: sweep the gap.
    const float gap = glm::length(s.point.position - last);
    const int steps = static_cast<int>(gap / (0.5f * eraser_radius)) + 1;
    for (int i = 1; i <= steps; ++i)
      erase_at(world, capture, last + (s.point.position - last) * (static_cast<float>(i) / static_cast<float>(steps)));
  }
}

void finish(ecs::World& world, StrokeCapture& capture) {
  const ecs::Entity e = capture.active;
  capture.active = ecs::null_entity;
  Stroke& stroke = world.get<Stroke>(e);
  stroke.finished = true;
  if (capture.kind == StrokeKind::ink) {
    push_edit(world, EditAction{EditKind::add_stroke, {e}});
    return;
  }
  // The eraser's own path is not part of the drawing.
  world.destroy(e);
  if (!capture.erased.empty()) push_edit(world, EditAction{EditKind::erase_strokes, capture.erased});
  capture.erased.clear();
}

}  // namespace

std::uint64_t strokes_the_eraser_looked_at() { return strokes_looked_at.load(std::memory_order_relaxed); }

void capture_strokes(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || frame->events.empty()) return;
  // While the presentation designs a footprint the pen is the studio operators': it leaves no ink.
  if (world.read_singleton<GroundDesign>() != nullptr) return;
  StrokeCapture& capture = world.singleton<StrokeCapture>();
  for (const InputEvent& e : frame->events) {
    if (!input::is_pen(e.kind) && !input::is_mouse(e.kind)) continue;
    const Sample s = to_sample(e);
    if (s.phase == PenPhase::press) {
      if (drawing(capture)) finish(world, capture);  // a lost release: close the old stroke first
      begin(world, capture, s);
    } else if (s.phase == PenPhase::drag && drawing(capture)) {
      extend(world, capture, s);
    } else if (s.phase == PenPhase::release && drawing(capture)) {
      if (s.point.position != world.read<Stroke>(capture.active).points.back().position &&
          e.kind != EventKind::pen_leave)
        extend(world, capture, s);
      finish(world, capture);
    }
  }
}

}  // namespace sks::systems
