#pragma once
// Turns the file's model (model_reader.hpp, and the same file's JSON, for what the model does not
// keep: KHR_lights_punctual links and node extras) into the shown scene: node placement, world-space
// triangles, cameras and lights, each checked. Used by the loader only.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "engine/gltf/data_use.hpp"
#include "engine/gltf/gltf_scene.hpp"

namespace sks::gltf {

// Fills `out` (adding to its warnings); `text` is the JSON `root` was parsed from (extras are
// kept as it writes them); `use` says which data is read (data_use.hpp).
void read_scene(const tinygltf::Model& model, const nlohmann::json& root, std::string_view text, const DataUse& use,
                const std::string& file, Scene& out);

}  // namespace sks::gltf
