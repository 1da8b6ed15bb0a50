#pragma once
// The `extras.sketchstage` object of a glTF node (docs/scene-format.md): whether the node is a
// building or scenery, its importance, its deformation and the shape it was drawn as. Read with every value range-checked
// (faults name the file and the JSON pointer); written back merged into what was there, so
// members this version does not know survive a save.

#include <cstdint>
#include <optional>
#include <string>

#include "components/building.hpp"
#include "game/presentation/scene/drawn_extras.hpp"

namespace sks::game {

enum class NodeRole : std::uint8_t { building, scenery };

struct BuildingSettings {
  bool present = false;            // the node has an `extras.sketchstage` object
  std::optional<NodeRole> role;    // `role`, when given
  std::uint8_t importance = 5;
  BuildingDeformation deformation;
  std::optional<DrawnShape> drawn;  // `drawn`: the shape it was made from (drawn_extras.hpp)
};

// `extras_json` is the node's `extras` as JSON text (empty: none); `node_pointer` is "/nodes/N".
BuildingSettings read_building_settings(const std::string& extras_json, const std::string& node_pointer,
                                        const std::string& file);

// The new `sketchstage` object: `old_extras_json`'s members (if any) with importance and
// deformation replaced.
std::string building_settings_json(const std::string& old_extras_json, std::uint8_t importance,
                                   const BuildingDeformation& deformation);

}  // namespace sks::game
