#pragma once
// Adds one mesh node to an existing glTF and changes nothing else: the new node's vertices go in a
// buffer of their own, embedded as a base64 data URI (so the file stays whole wherever it is
// copied), with its buffer views, accessors, material and mesh appended to the file's lists and the node put
// in the file's default scene. The file's other bytes stay as they were (its indentation, its
// key order, its numbers as written); for a GLB the binary chunk is kept byte for byte. Written by
// temporary file and rename, never half-written.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace sks::gltf {

struct AddedMesh {
  std::string name;
  std::vector<glm::vec3> positions;  // the node's own space, metres
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise from the front
  glm::dvec3 translation{0.0};
  glm::vec4 base_color{0.78f, 0.76f, 0.72f, 1.0f};  // linear RGBA of its material: light concrete
  std::string extras_json = "{}";    // the node's extras, as JSON text
};

// Reads `source`, adds `mesh` as a new node of its default scene and writes `target` (which may be
// `source`) in the same container; a target in another folder gets copies of the files the scene
// refers to beside it. Returns the new node's index. Throws GltfError naming the file and the fault
// (no scene to add to, a target of the other container, a mesh of no triangles or with indices
// past its vertices) before anything is written.
std::uint32_t add_mesh_node(const std::filesystem::path& source, const std::filesystem::path& target, const AddedMesh& mesh);

struct AddedNode {
  std::uint32_t node = 0;           // the new node's index
  std::vector<std::uint8_t> bytes;  // the file with it, in the same container
  std::vector<std::string> external_files;  // what the file refers to (scene_files.hpp), to copy beside another folder's target
};

// The same in memory: a file's bytes (`file` names it in messages) with `mesh` added.
AddedNode with_mesh_node(std::span<const std::uint8_t> bytes, const std::string& file, const AddedMesh& mesh);

// The same file with node `node` drawn by `mesh` instead (a building shaped again): the mesh and
// its data appended as for a new node, and the node's `mesh` member changed to it. The node's
// transform, extras and everything else stay; `mesh.name`, `translation` and `extras_json` are
// not used. Refused (GltfError) for a node the file does not have.
AddedNode with_mesh_replaced(std::span<const std::uint8_t> bytes, const std::string& file, std::uint32_t node, const AddedMesh& mesh);

}  // namespace sks::gltf
