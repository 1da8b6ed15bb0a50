#pragma once
// Reads the file's materials as far as the presentation draws them (metallic-roughness base
// colour and its texture, emissive and its texture, KHR_materials_emissive_strength, the normal
// texture and its scale, KHR_texture_transform, alpha mode and cutoff, double-sidedness),
// following each texture to its image and sampler. A value out of its range is a fault in the
// file (GltfError with its JSON pointer); something valid that is drawn without (a second texture
// coordinate set, a texture with no image this program can read) is a warning,
// "file: /pointer: what", and the material is kept.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "engine/gltf/gltf_scene.hpp"

namespace sks::gltf {

std::vector<Material> read_materials(const tinygltf::Model& model, const nlohmann::json& root, const std::string& file,
                                     std::vector<std::string>& warnings);

}  // namespace sks::gltf
