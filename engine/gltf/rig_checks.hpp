#pragma once
// Faults in what moves a glTF scene, which the presentation does not play: skins (joints,
// skeleton, inverse bind matrices), nodes' skins and morph weights, animations (channels,
// samplers, their key times and outputs). Warnings only (unread_checks.hpp); the values of their
// data are data_checks.hpp's.

#include <nlohmann/json.hpp>

#include "engine/gltf/json_warner.hpp"

namespace sks::gltf {

void warn_of_rig_faults(const nlohmann::json& root, const Warner& warn);

}  // namespace sks::gltf
