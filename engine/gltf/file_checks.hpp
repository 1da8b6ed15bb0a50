#pragma once
// The whole file checked, not only the part a scene shows: every buffer view, accessor, mesh,
// camera, node and scene, so that a malformed file is refused the same way whichever of its
// scenes is opened, and a later save cannot carry a fault along unnoticed.

#include <string>

#include <tiny_gltf.h>

namespace sks::gltf {

void check_file(const tinygltf::Model& model, const std::string& file);

}  // namespace sks::gltf
