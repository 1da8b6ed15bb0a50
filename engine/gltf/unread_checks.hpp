#pragma once
// Faults in the parts of a glTF file the presentation does not read or does not need to be right
// (animations, skins, morph targets, vertex attributes other than positions and texture
// coordinates, unused textures, empty arrays, undeclared extensions, the layout of data no mesh
// reads): each is a warning naming its JSON pointer, as the Khronos glTF-Validator would name it,
// so that the file opens and its author can still mend it. Never throws for the file's content.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace sks::gltf {

// `model` holds the buffers as loaded (buffer_loader.hpp); data that is not there is not looked at.
void warn_of_unread_faults(const nlohmann::json& root, const tinygltf::Model& model, const std::string& file,
                           std::vector<std::string>& warnings);

}  // namespace sks::gltf
