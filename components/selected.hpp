#pragma once
// On the building the presenter has selected (at most one): it is drawn highlighted, and sketched
// gestures deform it.

#include <cstdint>
#include <tuple>

#include "components/component_ids.hpp"

namespace sks {

struct Selected {
  static constexpr std::uint16_t component_id = component_ids::selected;
  static constexpr const char* component_name = "Selected";

  std::uint32_t since_tick = 0;  // when it was selected (the highlight fades in from there)

  static constexpr auto fields() { return std::make_tuple(&Selected::since_tick); }
};

}  // namespace sks
