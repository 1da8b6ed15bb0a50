#pragma once
// Which of a file's accessors, buffer views and buffers the presentation reads, and who refers to
// each: a fault in data that is read refuses the file, one in data that is not (normals, which are
// worked out again, animations, skins, morph targets) is only a warning, so that a file that can
// be opened is.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace sks::gltf {

struct DataUse {
  // Per accessor: where it is read, such as `/meshes/3 "Circle.003"/primitives/0/attributes/POSITION`;
  // empty when nothing read refers to it.
  std::vector<std::string> accessor_reader;
  // Per accessor: the first place that refers to it at all (read or not); empty when none does.
  std::vector<std::string> accessor_user;
  std::vector<std::string> view_reader;    // per buffer view: the reader of the first accessor read through it
  std::vector<bool> view_for_image;        // per buffer view: an image's data
  std::vector<std::string> buffer_reader;  // per buffer: the reader of the first view read from it
  std::vector<bool> buffer_for_image;      // per buffer: holds an image's data
};

// Positions, texture coordinates and indices of every mesh's triangle primitives are read (a mesh
// shows wherever a node places it); images' buffer views are wanted, not needed.
DataUse find_data_use(const tinygltf::Model& model, const nlohmann::json& root);

// `/meshes/3 "Circle.003"`: the pointer with the name, where it has one.
std::string named(const std::string& pointer, const std::string& name);

}  // namespace sks::gltf
