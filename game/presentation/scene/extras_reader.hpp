#pragma once
// Reads values out of a glTF file's `extras` with every fault naming the file and the JSON
// pointer of the value (docs/scene-format.md), for building and site settings alike: the one
// checked-JSON reader (engine/core/checked_json.hpp) over ordered JSON, failing as a glTF error.

#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/checked_json.hpp"
#include "engine/gltf/gltf_error.hpp"

namespace sks::game {

using ExtrasReader = CheckedJson<nlohmann::ordered_json, gltf::GltfError>;

// An `extras` value as JSON text, parsed; null for empty text.
nlohmann::ordered_json parse_extras(const std::string& extras_json);

}  // namespace sks::game
