#pragma once
// The node hierarchy of one glTF scene, walked from its roots without recursion: every child and
// root index must exist, no node may be its own ancestor (tinygltf 2.7 loads cycles, and a naive
// walk never ends) or have two parents, and every transform must be finite. The result is each
// shown node with its world matrix (parents' transforms composed), by node index.

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <tiny_gltf.h>

namespace sks::gltf {

struct PlacedNode {
  int index = 0;
  glm::dmat4 world{1.0};
};

// The node's own transform: `matrix`, or translation * rotation * scale.
glm::dmat4 local_transform(const tinygltf::Node& node, int index, const std::string& file);

// The shown scene's roots: the `scene` (or the first), or with no scenes at all every node that is
// nobody's child, so that a file of loose nodes still shows them. `pointer` names where they are
// listed ("/scenes/0/nodes", or "/nodes").
struct SceneRoots {
  std::vector<int> nodes;
  std::string pointer;
};
SceneRoots scene_roots(const tinygltf::Model& model, const std::string& file);

std::vector<PlacedNode> place_scene_nodes(const tinygltf::Model& model, const SceneRoots& roots, const std::string& file);

}  // namespace sks::gltf
