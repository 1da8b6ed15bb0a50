#pragma once
// EXT_mesh_gpu_instancing: a node's mesh drawn once per instance, each placed by its own
// translation, rotation and scale (accessors of as many elements) inside the node's transform,
// as forests and street furniture are exported. Read here into one transform per instance.

#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace sks::gltf {

// Where the extension's accessors are read, for data_use.hpp: "/nodes/N/extensions/EXT_mesh_gpu_instancing/attributes/NAME".
std::vector<std::pair<int, std::string>> instancing_accessors(const nlohmann::json& json_node, const std::string& node_pointer);

// Each instance's transform in the node's space (translation, then rotation, then scale applied
// to the mesh, as a node's TRS); nothing when the node has no such extension. Throws GltfError
// naming the pointer of a fault: attributes of the wrong type, counts that differ, values that
// are not finite, rotations that are not unit quaternions.
std::optional<std::vector<glm::dmat4>> instance_transforms(const tinygltf::Model& model, const nlohmann::json& json_node,
                                                           const std::string& node_pointer, const std::string& file);

}  // namespace sks::gltf
