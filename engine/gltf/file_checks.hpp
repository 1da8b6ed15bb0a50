#pragma once
// The whole file checked, not only the part a scene shows: every buffer view, accessor, mesh,
// camera, node and scene, so that a malformed file is refused the same way whichever of its
// scenes is opened, and a later save cannot carry a fault along unnoticed. A fault in data the
// presentation reads (data_use.hpp) throws, naming also where it is read (`/accessors/45: ...;
// read as /meshes/3 "Circle.003"/primitives/0/attributes/POSITION`); one in data it does not read
// is a warning that says so.

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "engine/gltf/data_use.hpp"

namespace sks::gltf {

void check_file(const tinygltf::Model& model, const DataUse& use, const std::string& file, std::vector<std::string>& warnings);

}  // namespace sks::gltf
