#include "engine/gltf/file_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>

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

// Why data that nothing reads is left unread, for the warning about a fault in it.
std::string unread_because(const std::string& user) {
  if (user.find("/targets/") != std::string::npos) return "morph targets are not applied";
  if (user.ends_with("/NORMAL")) return "normals are worked out from the positions";
  if (user.ends_with("/TANGENT")) return "tangents are worked out per pixel";
  if (user.rfind("/animations/", 0) == 0) return "animations are not played";
  if (user.rfind("/skins/", 0) == 0) return "skins are not posed";
  if (user.find("/attributes/") != std::string::npos) return "this attribute is not drawn";
  return "nothing refers to it";
}

// Runs `check`: a fault in what `reader` reads throws with the reader named; with no reader it
// becomes a warning ending in `unread`, which says what is left out.
template <class Check>
void checked(const std::string& reader, const std::string& unread, std::vector<std::string>& warnings, Check check) {
  try {
    check();
  } catch (const GltfError& e) {
    if (!reader.empty()) throw GltfError(std::string(e.what()) + "; read as " + reader);
    warnings.push_back(e.what() + unread);
  }
}

std::string unread_note(const std::string& user) {
  return (user.empty() ? "" : "; it is " + user) + ", which is not read (" + unread_because(user) + "): opened without it";
}

// A position beyond the accessor's declared min or max is a damaged file (an exporter writes
// them from the data): refused. Missing bounds only warn, as do looser ones (data_checks.hpp).
void check_bounds(const tinygltf::Accessor& a, int accessor, const std::vector<glm::vec3>& positions, const std::string& attribute,
                  const std::string& file, std::vector<std::string>& warnings) {
  const std::string ap = "/accessors/" + std::to_string(accessor);
  if (a.minValues.size() != 3 || a.maxValues.size() != 3) {
    warnings.push_back(file + ": " + attribute + ": accessor " + std::to_string(accessor) +
                       " has no min and max of 3 numbers each, which glTF requires of positions; opened without them");
    return;
  }
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  for (int c = 0; c < 3; ++c) {
    const auto ci = static_cast<std::size_t>(c);
    const double declared_lo = a.minValues[ci], declared_hi = a.maxValues[ci];
    // Exporters round the bounds they write; a thousandth of the extent covers that.
    const double slack = 1e-3 * std::max({1.0, std::abs(declared_lo), std::abs(declared_hi), declared_hi - declared_lo});
    if (lo[c] < declared_lo - slack || hi[c] > declared_hi + slack) {
      const auto beyond = std::find_if(positions.begin(), positions.end(),
                                       [&](const glm::vec3& p) { return p[c] < declared_lo - slack || p[c] > declared_hi + slack; });
      const bool below = (*beyond)[c] < declared_lo - slack;
      fail(file, ap + (below ? "/min/" : "/max/") + std::to_string(c),
           "position " + std::to_string(beyond - positions.begin()) + " has " + "xyz"[c] + " = " + std::to_string((*beyond)[c]) +
               ", " + (below ? "below the declared min " + std::to_string(declared_lo) : "above the declared max " + std::to_string(declared_hi)) +
               " (a damaged vertex?)");
    }
  }
}

void check_mesh(const tinygltf::Model& model, std::size_t m, const std::string& file, std::vector<std::string>& warnings) {
  const tinygltf::Mesh& mesh = model.meshes[m];
  const std::string mp = at("meshes", m);
  const std::string mesh_name = named(mp, mesh.name);
  if (mesh.primitives.empty()) fail(file, mp + "/primitives", "a mesh needs at least one primitive");
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& prim = mesh.primitives[p];
    const std::string pp = mp + "/primitives/" + std::to_string(p);
    const std::string named_pp = mesh_name + "/primitives/" + std::to_string(p);
    require_index(prim.material, model.materials, pp + "/material", "material", file);
    // A reference to nothing is a damaged file, whether or not the data would be read.
    for (const auto& [name, accessor] : prim.attributes)
      require_index(accessor, model.accessors, pp + "/attributes/" + name, "accessor", file);
    require_index(prim.indices, model.accessors, pp + "/indices", "accessor", file);
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end()) continue;  // allowed, and drawn as nothing (glTF 3.7.2.1)
    const bool triangles = prim.mode >= TINYGLTF_MODE_TRIANGLES;
    const std::string position_reader = named_pp + "/attributes/POSITION";
    const std::size_t vertices = model.accessors[static_cast<std::size_t>(position->second)].count;
    if (triangles)
      checked(position_reader, "", warnings, [&] {
        const std::vector<glm::vec3> positions = read_positions(model, position->second, pp + "/attributes/POSITION", file);
        check_bounds(model.accessors[static_cast<std::size_t>(position->second)], position->second, positions,
                     pp + "/attributes/POSITION", file, warnings);
      });
    for (const auto& [name, accessor] : prim.attributes) {
      const std::string ap = pp + "/attributes/" + name;
      const bool read = triangles && (name == "POSITION" || name == "TEXCOORD_0");
      const std::size_t count = model.accessors[static_cast<std::size_t>(accessor)].count;
      checked(read ? named_pp + "/attributes/" + name : "", unread_note(named_pp + "/attributes/" + name), warnings, [&] {
        if (count != vertices) fail(file, ap, "has " + std::to_string(count) + " elements, POSITION has " + std::to_string(vertices));
      });
    }
    if (prim.indices >= 0 && triangles)
      checked(named_pp + "/indices", "", warnings, [&] { read_indices(model, prim.indices, vertices, pp + "/indices", file); });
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
  // With one parent each, a cycle is a chain of parents that comes back to where it started. Each
  // node's chain is walked only as far as a node an earlier walk went through, so the check is one
  // pass however deep the hierarchy (walking every chain to its root took 17 s for 100,000 nodes).
  std::vector<std::size_t> walked_by(model.nodes.size(), 0);  // 0: no walk yet; else the walk's number
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (walked_by[i] != 0) continue;
    const std::size_t walk = i + 1;
    for (int p = static_cast<int>(i); p >= 0; p = parent[static_cast<std::size_t>(p)]) {
      const auto at_node = static_cast<std::size_t>(p);
      if (walked_by[at_node] == walk) fail(file, at("nodes", at_node), "is its own ancestor (the node hierarchy has a cycle)");
      if (walked_by[at_node] != 0) break;
      walked_by[at_node] = walk;
    }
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

void check_file(const tinygltf::Model& model, const DataUse& use, const std::string& file, std::vector<std::string>& warnings) {
  for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
    const std::string& reader = use.view_reader[i];
    if (reader.empty() && in_unloaded_buffer(model, static_cast<int>(i))) continue;  // warned of, and unread_checks.hpp checks its layout
    checked(reader, use.view_for_image[i] ? "; images in it are drawn without" : ", which nothing reads: opened without it", warnings,
            [&] { check_buffer_view(model, static_cast<int>(i), file); });
  }
  for (std::size_t i = 0; i < model.accessors.size(); ++i) {
    const tinygltf::Accessor& a = model.accessors[i];
    const std::string& reader = use.accessor_reader[i];
    if (reader.empty() && lies_in_unloaded_buffer(model, a)) continue;
    checked(reader, unread_note(use.accessor_user[i]), warnings, [&] { check_accessor(model, static_cast<int>(i), file); });
  }
  for (std::size_t m = 0; m < model.meshes.size(); ++m) check_mesh(model, m, file, warnings);
  check_nodes(model, file);
  if (model.defaultScene >= 0) require_index(model.defaultScene, model.scenes, "/scene", "scene", file);
}

}  // namespace sks::gltf
