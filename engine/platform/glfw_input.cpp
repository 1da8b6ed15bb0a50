#include "engine/platform/glfw_input.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>
#include <limits>

#include "engine/gfx/canvas_fit.hpp"
#include "engine/input/quantize.hpp"

namespace sks::platform {

namespace {

input::InputEvent event_of(input::EventKind kind, std::uint64_t time_us) {
  input::InputEvent event;
  event.kind = kind;
  event.time_us = time_us;
  return event;
}

void set_canvas_position(input::InputEvent& event, CursorPosition cursor, WindowExtent window) {
  const gfx::CanvasPoint canvas =
      gfx::target_to_canvas(gfx::fit_canvas(window.width, window.height), cursor.x, cursor.y);
  event.x = input::quantize_position(canvas.x);
  event.y = input::quantize_position(canvas.y);
}

}  // namespace

std::uint8_t mods_from_glfw(int glfw_mods) {
  std::uint8_t mods = 0;
  if ((glfw_mods & GLFW_MOD_SHIFT) != 0) mods |= input::key_mod::shift;
  if ((glfw_mods & GLFW_MOD_CONTROL) != 0) mods |= input::key_mod::ctrl;
  if ((glfw_mods & GLFW_MOD_ALT) != 0) mods |= input::key_mod::alt;
  if ((glfw_mods & GLFW_MOD_SUPER) != 0) mods |= input::key_mod::super;
  return mods;
}

std::uint64_t elapsed_us(double since_seconds, double now_seconds) {
  const double us = (now_seconds - since_seconds) * 1e6;
  if (!(us > 0.0)) return 0;
  if (us >= static_cast<double>(std::numeric_limits<std::uint64_t>::max())) return std::numeric_limits<std::uint64_t>::max();
  return static_cast<std::uint64_t>(std::llround(us));
}

input::InputEvent cursor_event(CursorPosition cursor, WindowExtent window, std::uint64_t time_us) {
  input::InputEvent event = event_of(input::EventKind::mouse_move, time_us);
  set_canvas_position(event, cursor, window);
  return event;
}

std::optional<input::InputEvent> mouse_button_event(int glfw_button, int glfw_action, int glfw_mods,
                                                    CursorPosition cursor, WindowExtent window,
                                                    std::uint64_t time_us) {
  input::MouseButton button;
  switch (glfw_button) {
    case GLFW_MOUSE_BUTTON_LEFT: button = input::MouseButton::left; break;
    case GLFW_MOUSE_BUTTON_RIGHT: button = input::MouseButton::right; break;
    case GLFW_MOUSE_BUTTON_MIDDLE: button = input::MouseButton::middle; break;
    default: return std::nullopt;
  }
  if (glfw_action != GLFW_PRESS && glfw_action != GLFW_RELEASE) return std::nullopt;
  input::InputEvent event =
      event_of(glfw_action == GLFW_PRESS ? input::EventKind::mouse_down : input::EventKind::mouse_up, time_us);
  event.button = static_cast<std::uint8_t>(button);
  event.mods = mods_from_glfw(glfw_mods);
  set_canvas_position(event, cursor, window);
  return event;
}

input::InputEvent scroll_event(double x_offset, double y_offset, std::uint64_t time_us) {
  input::InputEvent event = event_of(input::EventKind::scroll, time_us);
  event.x = input::quantize_scroll(x_offset);
  event.y = input::quantize_scroll(y_offset);
  return event;
}

std::optional<input::InputEvent> key_event(int glfw_key, int glfw_action, int glfw_mods, std::uint64_t time_us) {
  if (glfw_key == GLFW_KEY_UNKNOWN) return std::nullopt;
  if (glfw_action != GLFW_PRESS && glfw_action != GLFW_RELEASE) return std::nullopt;
  input::InputEvent event =
      event_of(glfw_action == GLFW_PRESS ? input::EventKind::key_down : input::EventKind::key_up, time_us);
  event.key = glfw_key;
  event.mods = mods_from_glfw(glfw_mods);
  return event;
}

input::InputEvent resize_event(int framebuffer_width, int framebuffer_height, std::uint64_t time_us) {
  input::InputEvent event = event_of(input::EventKind::window_resize, time_us);
  event.x = framebuffer_width;
  event.y = framebuffer_height;
  return event;
}

input::InputEvent focus_event(bool focused, std::uint64_t time_us) {
  return event_of(focused ? input::EventKind::window_focus : input::EventKind::window_blur, time_us);
}

input::InputEvent close_event(std::uint64_t time_us) { return event_of(input::EventKind::window_close, time_us); }

}  // namespace sks::platform
