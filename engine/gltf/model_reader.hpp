#pragma once
// The file's JSON (its shape already checked, json_shape.hpp) as a tinygltf model: every object
// the presentation reads, with tinygltf's defaults, but no buffer data yet (buffer_loader.hpp
// loads what is needed). Read here rather than by tinygltf 2.7's parser, which refuses valid
// files (an accessor without a buffer view, a .gltf buffer without a URI, an unknown accessor type
// that nothing reads) and whose messages name no place in the file.

#include <string>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace sks::gltf {

// Throws GltfError "file: /pointer: what" for a value beyond what tinygltf's types hold.
tinygltf::Model read_model(const nlohmann::json& root, const std::string& file);

}  // namespace sks::gltf
