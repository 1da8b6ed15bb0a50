#pragma once
// GLFW callback arguments -> InputEvent, as pure functions so tests can drive them without a
// display. Quantization happens here and only here (see engine/input/quantize.hpp); the tick is
// left 0 for the input gate to stamp.
//
// Cursor positions become canvas pixels through the inverse of the renderer's letterbox mapping
// (gfx::fit_canvas over the window's size in screen coordinates): for a 16:9 window that is
// exactly x * 1280 / window_width, y * 720 / window_height, and for any other aspect the pointer
// still lands where the drawn canvas is under the cursor.

#include <cstdint>
#include <optional>

#include "engine/input/event.hpp"

namespace sks::platform {

struct WindowExtent {  // the window's size in screen coordinates, the space cursor positions are in
  int width = 0;
  int height = 0;
};

struct CursorPosition {  // screen coordinates relative to the window's top-left corner
  double x = 0.0;
  double y = 0.0;
};

// GLFW_MOD_* bits -> input::key_mod bits (caps and num lock are dropped).
std::uint8_t mods_from_glfw(int glfw_mods);

// Microseconds between two glfwGetTime() readings, never negative.
std::uint64_t elapsed_us(double since_seconds, double now_seconds);

input::InputEvent cursor_event(CursorPosition cursor, WindowExtent window, std::uint64_t time_us);

// Left, right and middle buttons only; other buttons and actions give nothing.
std::optional<input::InputEvent> mouse_button_event(int glfw_button, int glfw_action, int glfw_mods,
                                                    CursorPosition cursor, WindowExtent window,
                                                    std::uint64_t time_us);

// x, y: the horizontal and vertical offsets in 1/256 step.
input::InputEvent scroll_event(double x_offset, double y_offset, std::uint64_t time_us);

// Presses and releases of known keys; repeats and GLFW_KEY_UNKNOWN give nothing.
std::optional<input::InputEvent> key_event(int glfw_key, int glfw_action, int glfw_mods, std::uint64_t time_us);

// x, y: the new framebuffer size in pixels.
input::InputEvent resize_event(int framebuffer_width, int framebuffer_height, std::uint64_t time_us);

input::InputEvent focus_event(bool focused, std::uint64_t time_us);

input::InputEvent close_event(std::uint64_t time_us);

}  // namespace sks::platform
