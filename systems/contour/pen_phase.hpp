#pragma once
// What a pointer event means to the studio's stroke operators: the tip (or left button) pressed,
// dragged or released. The eraser end and other buttons start nothing.

#include <glm/vec2.hpp>

#include "engine/input/event.hpp"
#include "engine/input/quantize.hpp"

namespace sks::contour {

enum class PenPhase { press, drag, release, none };

inline PenPhase pen_phase(const input::InputEvent& e) {
  using input::EventKind;
  const bool left = e.button == static_cast<std::uint8_t>(input::MouseButton::left);
  if ((e.kind == EventKind::pen_down && (e.pen_flags & input::pen_flag::eraser) == 0) ||
      (e.kind == EventKind::mouse_down && left))
    return PenPhase::press;
  if (e.kind == EventKind::pen_move || e.kind == EventKind::mouse_move) return PenPhase::drag;
  if (e.kind == EventKind::pen_up || e.kind == EventKind::pen_leave || (e.kind == EventKind::mouse_up && left))
    return PenPhase::release;
  return PenPhase::none;
}

inline glm::vec2 pen_position(const input::InputEvent& e) {
  return {input::position_pixels(e.x), input::position_pixels(e.y)};
}

}  // namespace sks::contour
