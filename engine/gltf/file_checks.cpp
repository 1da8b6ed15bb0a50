#include "engine/gltf/file_checks.hpp"

#include "engine/gltf/accessor_reader.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/node_graph.hpp"

namespace sks::gltf {

namespace {

std::string at(const char* array, std::size_t i) { return std::string("/") + array + "/" + std::to_string(i); }

template <class T>
void require_index(int index, const std::vector<T>& items, const std::string& pointer, const char* what, const std::string& file) {
  if (index >= 0 && static_cast<std::size_t>(index) >= items.size())
    fail(file, pointer, std::string(what) + " " + std::to_string(index) + " does not exist");
}

void check_mesh(const tinygltf::Model& model, std::size_t m, const std::string& file) {
  const tinygltf::Mesh& mesh = model.meshes[m];
  if (mesh.primitives.empty()) fail(file, at("meshes", m) + "/primitives", "a mesh needs at least one primitive");
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& prim = mesh.primitives[p];
    const std::string pp = at("meshes", m) + "/primitives/" + std::to_string(p);
    require_index(prim.material, model.materials, pp + "/material", "material", file);
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end()) continue;  // allowed, and drawn as nothing (glTF 3.7.2.1)
    const std::size_t vertices = read_positions(model, position->second, pp + "/attributes/POSITION", file).size();
    for (const auto& [name, accessor] : prim.attributes) {
      const std::string ap = pp + "/attributes/" + name;
      require_index(accessor, model.accessors, ap, "accessor", file);
      if (accessor < 0) fail(file, ap, "accessor " + std::to_string(accessor) + " does not exist");
      if (model.accessors[static_cast<std::size_t>(accessor)].count != vertices)
        fail(file, ap, "has " + std::to_string(model.accessors[static_cast<std::size_t>(accessor)].count) +
                           " elements, POSITION has " + std::to_string(vertices));
    }
    if (prim.indices >= 0) read_indices(model, prim.indices, vertices, pp + "/indices", file);
  }
}

void check_nodes(const tinygltf::Model& model, const std::string& file) {
  std::vector<int> parent(model.nodes.size(), -1);
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const tinygltf::Node& node = model.nodes[i];
    const std::string np = at("nodes", i);
    require_index(node.mesh, model.meshes, np + "/mesh", "mesh", file);
    require_index(node.camera, model.cameras, np + "/camera", "camera", file);
    if (!node.matrix.empty() && (!node.translation.empty() || !node.rotation.empty() || !node.scale.empty()))
      fail(file, np, "has both a matrix and translation, rotation or scale");
    local_transform(node, static_cast<int>(i), file);
    for (std::size_t c = 0; c < node.children.size(); ++c) {
      const int child = node.children[c];
      const std::string cp = np + "/children/" + std::to_string(c);
      if (child < 0 || static_cast<std::size_t>(child) >= model.nodes.size()) fail(file, cp, "node " + std::to_string(child) + " does not exist");
      if (parent[static_cast<std::size_t>(child)] >= 0)
        fail(file, cp, "node " + std::to_string(child) + " already has parent " + std::to_string(parent[static_cast<std::size_t>(child)]));
      parent[static_cast<std::size_t>(child)] = static_cast<int>(i);
    }
  }
  // With one parent each, a cycle is a chain of parents that comes back to where it started.
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    int p = parent[i];
    for (std::size_t steps = 0; p >= 0; ++steps, p = parent[static_cast<std::size_t>(p)])
      if (static_cast<std::size_t>(p) == i || steps > model.nodes.size())
        fail(file, at("nodes", i), "is its own ancestor (the node hierarchy has a cycle)");
  }
  for (std::size_t s = 0; s < model.scenes.size(); ++s)
    for (std::size_t r = 0; r < model.scenes[s].nodes.size(); ++r) {
      const int root = model.scenes[s].nodes[r];
      const std::string rp = at("scenes", s) + "/nodes/" + std::to_string(r);
      if (root < 0 || static_cast<std::size_t>(root) >= model.nodes.size()) fail(file, rp, "node " + std::to_string(root) + " does not exist");
      if (parent[static_cast<std::size_t>(root)] >= 0) fail(file, rp, "node " + std::to_string(root) + " is not a root (it has a parent)");
    }
}

}  // namespace

void check_file(const tinygltf::Model& model, const std::string& file) {
  for (std::size_t i = 0; i < model.bufferViews.size(); ++i) check_buffer_view(model, static_cast<int>(i), file);
  for (std::size_t i = 0; i < model.accessors.size(); ++i) check_accessor(model, static_cast<int>(i), file);
  for (std::size_t m = 0; m < model.meshes.size(); ++m) check_mesh(model, m, file);
  check_nodes(model, file);
  if (model.defaultScene >= 0) require_index(model.defaultScene, model.scenes, "/scene", "scene", file);
}

}  // namespace sks::gltf
