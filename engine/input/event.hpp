#pragma once
// The one event model for everything from outside: pen, mouse, keys, scroll and window events,
// in the exact quantized form that is recorded and that the simulation sees. Plain data with
// integer fields only, so recording and replaying cannot round differently.
//
// Units: positions in 1/256 canvas pixel (1280x720 canvas, origin top-left, y down); pressure in
// 1/65535; tilt in 1/100 degree; scroll in 1/256 step; device time in microseconds.

#include <cstdint>
#include <tuple>

namespace sks::input {

enum class EventKind : std::uint8_t {
  none = 0,
  pen_down,    // tip touches
  pen_move,    // tip on the surface, moving
  pen_up,      // tip leaves
  pen_hover,   // in range, tip up
  pen_leave,   // out of range
  mouse_down,
  mouse_up,
  mouse_move,
  scroll,
  key_down,
  key_up,
  window_resize,  // x, y: new framebuffer size in pixels
  window_focus,
  window_blur,
  window_close,
  count_
};

namespace pen_flag {
inline constexpr std::uint8_t tip = 1u << 0;
inline constexpr std::uint8_t barrel = 1u << 1;
inline constexpr std::uint8_t eraser = 1u << 2;
inline constexpr std::uint8_t in_range = 1u << 3;
inline constexpr std::uint8_t barrel2 = 1u << 4;  // the second barrel button, its own button, never the eraser
}  // namespace pen_flag

namespace key_mod {
inline constexpr std::uint8_t shift = 1u << 0;
inline constexpr std::uint8_t ctrl = 1u << 1;
inline constexpr std::uint8_t alt = 1u << 2;
inline constexpr std::uint8_t super = 1u << 3;
}  // namespace key_mod

enum class MouseButton : std::uint8_t { left = 0, right = 1, middle = 2 };

struct InputEvent {
  std::uint32_t tick = 0;  // the tick that consumes the event
  EventKind kind = EventKind::none;
  std::uint8_t pen_flags = 0;
  std::uint8_t button = 0;
  std::uint8_t mods = 0;
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::uint16_t pressure = 0;
  std::int16_t tilt_x = 0;
  std::int16_t tilt_y = 0;
  std::int32_t key = 0;
  std::uint64_t time_us = 0;

  static constexpr auto fields() {
    return std::make_tuple(&InputEvent::tick, &InputEvent::kind, &InputEvent::pen_flags, &InputEvent::button,
                           &InputEvent::mods, &InputEvent::x, &InputEvent::y, &InputEvent::pressure,
                           &InputEvent::tilt_x, &InputEvent::tilt_y, &InputEvent::key, &InputEvent::time_us);
  }
  friend bool operator==(const InputEvent&, const InputEvent&) = default;
};

inline constexpr bool is_pen(EventKind k) { return k >= EventKind::pen_down && k <= EventKind::pen_leave; }
inline constexpr bool is_mouse(EventKind k) { return k >= EventKind::mouse_down && k <= EventKind::mouse_move; }
inline constexpr bool is_key(EventKind k) { return k == EventKind::key_down || k == EventKind::key_up; }

const char* to_string(EventKind kind);

}  // namespace sks::input
