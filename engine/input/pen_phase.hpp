#pragma once
// What a pen or mouse event means to whatever draws with it, decoded in one place: the pen (either
// end) or the left button pressed, dragged or released, and where. The drawing's strokes take both
// pen ends (the eraser erases); the studio's operators take the tip only (tip_phase): the eraser
// end and other buttons start nothing there.

#include <glm/vec2.hpp>

#include "engine/input/event.hpp"
#include "engine/input/quantize.hpp"

namespace sks::input {

enum class PenPhase { press, drag, release, none };

// Pressure a mouse drag draws with: mice have no pressure sensor.
inline constexpr float mouse_pressure = 0.5f;

inline bool is_left_button(const InputEvent& e) { return e.button == static_cast<std::uint8_t>(MouseButton::left); }
inline bool uses_eraser(const InputEvent& e) { return is_pen(e.kind) && (e.pen_flags & pen_flag::eraser) != 0; }

// A move is a drag whatever is held: only a press starts anything, so a move without one does nothing.
inline PenPhase pen_phase(const InputEvent& e) {
  if (e.kind == EventKind::pen_down || (e.kind == EventKind::mouse_down && is_left_button(e))) return PenPhase::press;
  if (e.kind == EventKind::pen_move || e.kind == EventKind::mouse_move) return PenPhase::drag;
  if (e.kind == EventKind::pen_up || e.kind == EventKind::pen_leave || (e.kind == EventKind::mouse_up && is_left_button(e)))
    return PenPhase::release;
  return PenPhase::none;
}

// The same for the tip alone: the eraser end presses nothing.
inline PenPhase tip_phase(const InputEvent& e) {
  const PenPhase phase = pen_phase(e);
  return phase == PenPhase::press && uses_eraser(e) ? PenPhase::none : phase;
}

inline glm::vec2 pen_position(const InputEvent& e) { return {position_pixels(e.x), position_pixels(e.y)}; }

}  // namespace sks::input
