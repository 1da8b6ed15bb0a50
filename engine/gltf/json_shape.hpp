#pragma once
// The types and required members of what a presentation reads from a glTF file (accessors,
// buffer views, buffers, meshes, nodes, scenes, cameras, materials, textures, samplers,
// images), checked in its JSON before tinygltf sees it: tinygltf 2.7 drops a member of the wrong
// type without a word (a node's `"mesh": "0"` loses the building) and names a missing one
// without saying where.

#include <string>

#include <nlohmann/json.hpp>

namespace sks::gltf {

// Throws GltfError "file: /json/pointer: what is wrong" for the first member of the wrong type or
// the first required member missing, in document order of the top-level arrays.
void check_json_shape(const nlohmann::json& root, const std::string& file);

}  // namespace sks::gltf
