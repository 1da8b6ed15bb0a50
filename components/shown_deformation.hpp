#pragma once
// The deformation a building shows now, on its entity: it eases toward the Building's target
// deformation tick by tick (systems/building/deformation_easing.hpp), so every change animates.

#include <cstdint>
#include <tuple>

#include "components/component_ids.hpp"
#include "components/building.hpp"

namespace sks {

struct ShownDeformation {
  static constexpr std::uint16_t component_id = component_ids::shown_deformation;
  static constexpr const char* component_name = "ShownDeformation";

  BuildingDeformation deformation;

  static constexpr auto fields() { return std::make_tuple(&ShownDeformation::deformation); }
};

}  // namespace sks
