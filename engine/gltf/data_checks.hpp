#pragma once
// Faults in the values of a file's data, found where the data is loaded: accessor bounds that do
// not match their elements, colours beyond 0..1, normals and tangents that are not unit length,
// skin weights that do not sum to one, animation key times that go back, rotations that are not
// unit quaternions, inverse bind matrices that are not affine. None of it is read by the
// presentation (positions' bounds are checked where they are read, file_checks.hpp): each is a
// warning naming the place.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace sks::gltf {

void warn_of_data_faults(const nlohmann::json& root, const tinygltf::Model& model, const std::string& file,
                         std::vector<std::string>& warnings);

}  // namespace sks::gltf
