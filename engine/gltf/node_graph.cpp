#include "engine/gltf/node_graph.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

std::string node_pointer(int i) { return "/nodes/" + std::to_string(i); }

void require_finite(const std::vector<double>& values, std::size_t size, const std::string& pointer, const std::string& file) {
  if (values.size() != size) fail(file, pointer, "must have " + std::to_string(size) + " numbers, has " + std::to_string(values.size()));
  for (double v : values)
    if (!std::isfinite(v)) fail(file, pointer, "holds a number that is not finite");
}

}  // namespace

glm::dmat4 local_transform(const tinygltf::Node& node, int index, const std::string& file) {
  const std::string np = node_pointer(index);
  if (!node.matrix.empty()) {
    require_finite(node.matrix, 16, np + "/matrix", file);
    return glm::make_mat4(node.matrix.data());  // glTF matrices are column-major, as GLM's
  }
  glm::dmat4 m(1.0);
  if (!node.translation.empty()) {
    require_finite(node.translation, 3, np + "/translation", file);
    m[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  }
  if (!node.rotation.empty()) {
    require_finite(node.rotation, 4, np + "/rotation", file);
    const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // glTF stores x, y, z, w
    const double length = glm::length(q);
    // Exporters round unit quaternions to a few digits; anything far off is a broken file.
    if (!(std::abs(length - 1.0) < 1e-2)) fail(file, np + "/rotation", "is not a unit quaternion");
    m = m * glm::mat4_cast(q / length);
  }
  if (!node.scale.empty()) {
    require_finite(node.scale, 3, np + "/scale", file);
    m = m * glm::scale(glm::dmat4(1.0), glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  }
  return m;
}

SceneRoots scene_roots(const tinygltf::Model& model, const std::string& file) {
  SceneRoots roots;
  if (!model.scenes.empty()) {
    const int scene = model.defaultScene < 0 ? 0 : model.defaultScene;
    if (static_cast<std::size_t>(scene) >= model.scenes.size()) fail(file, "/scene", "scene " + std::to_string(scene) + " does not exist");
    roots.nodes = model.scenes[static_cast<std::size_t>(scene)].nodes;
    roots.pointer = "/scenes/" + std::to_string(scene) + "/nodes";
    return roots;
  }
  std::vector<std::uint8_t> is_child(model.nodes.size(), 0);
  for (const tinygltf::Node& node : model.nodes)
    for (int child : node.children)
      if (child >= 0 && static_cast<std::size_t>(child) < is_child.size()) is_child[static_cast<std::size_t>(child)] = 1;
  for (std::size_t i = 0; i < is_child.size(); ++i)
    if (!is_child[i]) roots.nodes.push_back(static_cast<int>(i));
  roots.pointer = "/nodes";
  return roots;
}

std::vector<PlacedNode> place_scene_nodes(const tinygltf::Model& model, const SceneRoots& roots, const std::string& file) {
  const std::size_t n = model.nodes.size();
  // 0: not reached, 1: on the path from a root, 2: finished.
  std::vector<std::uint8_t> state(n, 0);
  std::vector<PlacedNode> placed;
  struct Step {
    int node;
    bool leaving;
    glm::dmat4 parent;
  };
  std::vector<Step> stack;
  for (std::size_t r = roots.nodes.size(); r-- > 0;) {
    const int root = roots.nodes[r];
    if (root < 0 || static_cast<std::size_t>(root) >= n)
      fail(file, roots.pointer + "/" + std::to_string(r), "node " + std::to_string(root) + " does not exist");
    stack.push_back({root, false, glm::dmat4(1.0)});
  }
  while (!stack.empty()) {
    const Step step = stack.back();
    stack.pop_back();
    const auto i = static_cast<std::size_t>(step.node);
    if (step.leaving) {
      state[i] = 2;
      continue;
    }
    if (state[i] == 1) fail(file, node_pointer(step.node), "is its own ancestor (the node hierarchy has a cycle)");
    if (state[i] == 2) fail(file, node_pointer(step.node), "is reached twice (two parents, or listed twice in the scene)");
    state[i] = 1;
    const tinygltf::Node& node = model.nodes[i];
    const glm::dmat4 world = step.parent * local_transform(node, step.node, file);
    placed.push_back({step.node, world});
    stack.push_back({step.node, true, world});
    for (std::size_t c = node.children.size(); c-- > 0;) {
      const int child = node.children[c];
      if (child < 0 || static_cast<std::size_t>(child) >= n)
        fail(file, node_pointer(step.node) + "/children/" + std::to_string(c), "node " + std::to_string(child) + " does not exist");
      if (state[static_cast<std::size_t>(child)] == 1)
        fail(file, node_pointer(step.node) + "/children/" + std::to_string(c),
             "node " + std::to_string(child) + " is an ancestor (the node hierarchy has a cycle)");
      stack.push_back({child, false, world});
    }
  }
  std::sort(placed.begin(), placed.end(), [](const PlacedNode& a, const PlacedNode& b) { return a.index < b.index; });
  return placed;
}

}  // namespace sks::gltf
