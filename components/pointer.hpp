#pragma once
// Where the pointer is and what it is doing, pen or mouse, as of the end of the current tick.

#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>

#include "components/component_ids.hpp"

namespace sks {

struct PointerState {
  static constexpr std::uint16_t component_id = component_ids::pointer_state;
  static constexpr const char* component_name = "PointerState";

  glm::vec2 position{0.0f};  // canvas pixels
  float pressure = 0.0f;     // 0..1
  glm::vec2 tilt{0.0f};      // degrees, x and y
  std::uint8_t pen_flags = 0;
  bool tip_down = false;
  bool in_range = false;
  bool from_pen = false;
  std::uint64_t time_us = 0;

  static constexpr auto fields() {
    return std::make_tuple(&PointerState::position, &PointerState::pressure, &PointerState::tilt,
                           &PointerState::pen_flags, &PointerState::tip_down, &PointerState::in_range,
                           &PointerState::from_pen, &PointerState::time_us);
  }
};

struct KeyboardState {
  static constexpr std::uint16_t component_id = component_ids::keyboard_state;
  static constexpr const char* component_name = "KeyboardState";

  std::uint8_t mods = 0;
  std::vector<std::int32_t> held;  // ascending key codes

  static constexpr auto fields() { return std::make_tuple(&KeyboardState::mods, &KeyboardState::held); }
};

}  // namespace sks
