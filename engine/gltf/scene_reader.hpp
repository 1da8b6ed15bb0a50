#pragma once
// Turns a loaded tinygltf model (and the same file's JSON, for what tinygltf 2.7 does not keep:
// KHR_lights_punctual links and node extras) into the shown scene: node placement, world-space
// triangles, cameras and lights, each checked. Used by the loader only.

#include <string>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "engine/gltf/gltf_scene.hpp"

namespace sks::gltf {

Scene read_scene(const tinygltf::Model& model, const nlohmann::json& root, const std::string& file);

}  // namespace sks::gltf
