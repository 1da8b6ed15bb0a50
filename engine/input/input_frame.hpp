#pragma once
// The events of the current tick, as the simulation sees them: a singleton component that the
// Simulation fills before the systems run. Systems read it; they never see the platform.

#include <cstdint>
#include <tuple>
#include <vector>

#include "engine/input/event.hpp"

namespace sks::input {

struct InputFrame {
  static constexpr std::uint16_t component_id = 16;
  static constexpr const char* component_name = "InputFrame";

  std::vector<InputEvent> events;

  static constexpr auto fields() { return std::make_tuple(&InputFrame::events); }
};

}  // namespace sks::input
