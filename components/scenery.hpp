#pragma once
// A mesh node of the site that is not a building (ground, trees, water, courts): drawn and
// shadowed, never deformed. Its geometry is the SceneMesh on the same entity.

#include <cstdint>
#include <string>
#include <tuple>

#include "components/component_ids.hpp"

namespace sks {

struct Scenery {
  static constexpr std::uint16_t component_id = component_ids::scenery;
  static constexpr const char* component_name = "Scenery";

  std::uint32_t node = 0;  // glTF node index
  std::string name;

  static constexpr auto fields() { return std::make_tuple(&Scenery::node, &Scenery::name); }
};

}  // namespace sks
