#pragma once
// Gathers the file's images still encoded: those in a buffer view or a data: URI come from
// tinygltf (its image callback keeps the bytes, store_encoded_image), files beside the glTF are
// read here, confined to its folder. An image that cannot be had is a warning with its pointer
// and an empty Image, never a fault: the scene is drawn without it.

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "engine/gltf/confined_files.hpp"
#include "engine/gltf/gltf_scene.hpp"

namespace sks::gltf {

// A tinygltf LoadImageDataFunction that keeps the encoded bytes in image->image, undecoded.
bool store_encoded_image(tinygltf::Image* image, int index, std::string* err, std::string* warn, int width, int height,
                         const unsigned char* bytes, int size, void* user);

std::vector<Image> read_images(const tinygltf::Model& model, const ConfinedFolder& folder, const std::string& file,
                               std::vector<std::string>& warnings);

}  // namespace sks::gltf
