#include "systems/pointer/pointer_system.hpp"

#include <algorithm>

#include "components/pointer.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/pen_phase.hpp"
#include "engine/input/quantize.hpp"

namespace sks::systems {

namespace {

using input::EventKind;
using input::InputEvent;

void apply_pen(PointerState& p, const InputEvent& e) {
  p.position = input::pen_position(e);
  p.pressure = input::pressure_unit(e.pressure);
  p.tilt = {input::tilt_degrees(e.tilt_x), input::tilt_degrees(e.tilt_y)};
  p.pen_flags = e.pen_flags;
  const input::PenPhase phase = input::pen_phase(e);
  p.tip_down = phase == input::PenPhase::press || phase == input::PenPhase::drag;
  p.in_range = e.kind != EventKind::pen_leave;
  p.from_pen = true;
  p.time_us = e.time_us;
}

void apply_mouse(PointerState& p, const InputEvent& e) {
  p.position = input::pen_position(e);
  const input::PenPhase phase = input::pen_phase(e);
  if (phase == input::PenPhase::press) p.tip_down = true;
  if (phase == input::PenPhase::release) p.tip_down = false;
  p.pressure = p.tip_down ? input::mouse_pressure : 0.0f;
  p.tilt = glm::vec2(0.0f);
  p.pen_flags = 0;
  p.in_range = true;
  p.from_pen = false;
  p.time_us = e.time_us;
}

void apply_key(KeyboardState& k, const InputEvent& e) {
  k.mods = e.mods;
  const auto at = std::lower_bound(k.held.begin(), k.held.end(), e.key);
  const bool held = at != k.held.end() && *at == e.key;
  if (e.kind == EventKind::key_down && !held) k.held.insert(at, e.key);
  if (e.kind == EventKind::key_up && held) k.held.erase(at);
}

}  // namespace

void update_pointer(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || frame->events.empty()) return;
  PointerState& pointer = world.singleton<PointerState>();
  KeyboardState& keyboard = world.singleton<KeyboardState>();
  for (const InputEvent& e : frame->events) {
    if (input::is_pen(e.kind)) apply_pen(pointer, e);
    else if (input::is_mouse(e.kind)) apply_mouse(pointer, e);
    else if (input::is_key(e.kind)) apply_key(keyboard, e);
    else if (e.kind == EventKind::window_blur) {
      // Releases that happen while another window has focus never arrive.
      keyboard.held.clear();
      keyboard.mods = 0;
    }
  }
}

}  // namespace sks::systems
