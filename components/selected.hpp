#pragma once
// On the building the presenter has selected (at most one): it is drawn highlighted, and sketched
// gestures deform it.

#include <cstdint>
#include <tuple>

namespace sks {

struct Selected {
  static constexpr std::uint16_t component_id = 58;
  static constexpr const char* component_name = "Selected";

  std::uint32_t since_tick = 0;  // when it was selected (the highlight fades in from there)

  static constexpr auto fields() { return std::make_tuple(&Selected::since_tick); }
};

}  // namespace sks
