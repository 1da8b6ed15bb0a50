#pragma once
// A start or a stop of the automatic layout, asked for by a system that is not the layout (the
// presentation's keys): it lives on the asker's entity until the layout takes it, in the same tick
// (systems/layout/automatic_layout_system.hpp), so no tick's state ever holds one.

#include <cstdint>
#include <tuple>

#include "components/component_ids.hpp"

namespace sks {

enum class LayoutAction : std::uint8_t { start, stop };

struct LayoutRequest {
  static constexpr std::uint16_t component_id = component_ids::layout_request;
  static constexpr const char* component_name = "LayoutRequest";

  LayoutAction action = LayoutAction::start;

  static constexpr auto fields() { return std::make_tuple(&LayoutRequest::action); }
};

}  // namespace sks
