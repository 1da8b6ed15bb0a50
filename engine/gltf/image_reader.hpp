#pragma once
// Gathers the file's images still encoded, from a buffer view, a data: URI (image/png or
// image/jpeg) or a file beside the glTF, confined to its folder. An image that cannot be had is a warning with its pointer
// and an empty Image, never a fault: the scene is drawn without it.

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "engine/gltf/confined_files.hpp"
#include "engine/gltf/gltf_scene.hpp"

namespace sks::gltf {

std::vector<Image> read_images(const tinygltf::Model& model, const ConfinedFolder& folder, const std::string& file,
                               std::vector<std::string>& warnings);

}  // namespace sks::gltf
