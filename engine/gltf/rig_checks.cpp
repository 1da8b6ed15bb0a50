#include "engine/gltf/rig_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "engine/gltf/json_access.hpp"

namespace sks::gltf {

namespace {

using nlohmann::json;
using namespace json_access;

// The node tree's parents, for skins' roots (the tree itself is checked by file_checks.hpp).
std::vector<std::optional<std::size_t>> parents(const json& root) {
  std::vector<std::optional<std::size_t>> parent(count(root, "nodes"));
  for (std::size_t n = 0; n < parent.size(); ++n)
    if (const json* children = member(root["nodes"][n], "children"); children != nullptr && children->is_array())
      for (const json& c : *children)
        if (const auto i = index(&c); i && *i < parent.size() && !parent[*i]) parent[*i] = n;
  return parent;
}

std::size_t tree_root(const std::vector<std::optional<std::size_t>>& parent, std::size_t n) {
  for (std::size_t steps = 0; parent[n] && steps <= parent.size(); ++steps) n = *parent[n];
  return n;
}

bool is_ancestor_or_self(const std::vector<std::optional<std::size_t>>& parent, std::size_t ancestor, std::size_t n) {
  for (std::size_t steps = 0; steps <= parent.size(); ++steps) {
    if (n == ancestor) return true;
    if (!parent[n]) return false;
    n = *parent[n];
  }
  return false;
}

// The nodes of every scene, by scene.
std::vector<std::set<std::size_t>> scene_members(const json& root) {
  std::vector<std::set<std::size_t>> scenes;
  const std::size_t nodes = count(root, "nodes");
  for (std::size_t s = 0; s < count(root, "scenes"); ++s) {
    std::set<std::size_t> in;
    std::vector<std::size_t> open;
    if (const json* roots = member(root["scenes"][s], "nodes"); roots != nullptr && roots->is_array())
      for (const json& r : *roots)
        if (const auto i = index(&r); i && *i < nodes) open.push_back(*i);
    while (!open.empty() && in.size() <= nodes) {
      const std::size_t n = open.back();
      open.pop_back();
      if (!in.insert(n).second) continue;
      if (const json* children = member(root["nodes"][n], "children"); children != nullptr && children->is_array())
        for (const json& c : *children)
          if (const auto i = index(&c); i && *i < nodes) open.push_back(*i);
    }
    scenes.push_back(std::move(in));
  }
  return scenes;
}

void check_skins(const json& root, const Warner& warn) {
  const auto parent = parents(root);
  const std::size_t nodes = parent.size();
  const json* skins = member(root, "skins");
  if (skins == nullptr || !skins->is_array()) return;
  for (std::size_t s = 0; s < skins->size(); ++s) {
    const json& skin = (*skins)[s];
    const std::string sp = "/skins/" + std::to_string(s);
    const json* joints = member(skin, "joints");
    if (joints == nullptr || !joints->is_array()) {
      require(skin, "joints", sp, warn);
      continue;
    }
    std::vector<std::size_t> known;
    for (std::size_t j = 0; j < joints->size(); ++j) {
      const auto i = index(&(*joints)[j]);
      if (!i || *i >= nodes) warn(sp + "/joints/" + std::to_string(j), "refers to node " + (*joints)[j].dump() + ", which does not exist");
      else known.push_back(*i);
    }
    if (!known.empty() && (known.size() != joints->size() || std::any_of(known.begin(), known.end(), [&](std::size_t j) {
                             return tree_root(parent, j) != tree_root(parent, known[0]);
                           })))
      warn(sp + "/joints", "the joints have no common root");
    check_reference(skin, "skeleton", root, "nodes", sp, warn);
    if (const auto skeleton = index(skin, "skeleton"); skeleton && *skeleton < nodes)
      if (std::any_of(known.begin(), known.end(), [&](std::size_t j) { return !is_ancestor_or_self(parent, *skeleton, j); }))
        warn(sp + "/skeleton", "is not the root of every joint");
    check_reference(skin, "inverseBindMatrices", root, "accessors", sp, warn);
    if (const auto ibm = index(skin, "inverseBindMatrices"); ibm && *ibm < count(root, "accessors")) {
      const json& a = root["accessors"][*ibm];
      if (text(a, "type") != "MAT4" || index(a, "componentType") != std::size_t{5126})
        warn(sp + "/inverseBindMatrices", "inverse bind matrices must be MAT4 FLOAT");
      if (index(a, "count").value_or(0) < joints->size()) warn(sp + "/inverseBindMatrices", "fewer matrices than joints");
      if (const auto view = index(a, "bufferView"); view && *view < count(root, "bufferViews") && member(root["bufferViews"][*view], "byteStride"))
        warn(sp + "/inverseBindMatrices", "its bufferView has a byteStride, which matrices of a skin may not");
    }
  }
}

bool placed_by_matrix(const json& node) {
  return member(node, "matrix") != nullptr;
}

std::size_t morph_targets(const json& root, const json& node) {
  const auto mesh = index(node, "mesh");
  if (!mesh || *mesh >= count(root, "meshes")) return 0;
  const json* primitives = member(root["meshes"][*mesh], "primitives");
  if (primitives == nullptr || !primitives->is_array() || primitives->empty()) return 0;
  const json* targets = member((*primitives)[0], "targets");
  return targets != nullptr && targets->is_array() ? targets->size() : 0;
}

bool mesh_is_skinned(const json& root, std::size_t mesh) {
  const json* primitives = member(root["meshes"][mesh], "primitives");
  if (primitives == nullptr || !primitives->is_array()) return false;
  return std::all_of(primitives->begin(), primitives->end(), [](const json& p) {
    const json* a = member(p, "attributes");
    return a != nullptr && a->contains("JOINTS_0") && a->contains("WEIGHTS_0");
  });
}

// Column-major: the last row 0 0 0 1, and the columns of the upper 3x3 at right angles.
bool is_trs(const json& matrix) {
  double m[16];
  for (std::size_t i = 0; i < 16; ++i) {
    if (!matrix[i].is_number()) return true;  // the shape check names it
    m[i] = matrix[i].get<double>();
  }
  if (m[3] != 0.0 || m[7] != 0.0 || m[11] != 0.0 || m[15] != 1.0) return false;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const double* u = m + 4 * a;
      const double* v = m + 4 * b;
      const double dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
      const double lengths = std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
      if (std::abs(dot) > 1e-5 * lengths) return false;
    }
  return true;
}

void check_nodes(const json& root, const Warner& warn) {
  const json* nodes = member(root, "nodes");
  if (nodes == nullptr || !nodes->is_array()) return;
  const auto scenes = scene_members(root);
  for (std::size_t n = 0; n < nodes->size(); ++n) {
    const json& node = (*nodes)[n];
    const std::string np = "/nodes/" + std::to_string(n);
    const auto mesh = index(node, "mesh");
    const bool has_mesh = mesh && *mesh < count(root, "meshes");
    if (const json* weights = member(node, "weights")) {
      if (!has_mesh) warn(np + "/weights", "weights without a mesh to morph");
      else if (weights->is_array() && weights->size() != morph_targets(root, node)) warn(np + "/weights", "one weight per morph target is needed");
    }
    if (const json* matrix = member(node, "matrix"); matrix != nullptr && matrix->is_array() && matrix->size() == 16 && !is_trs(*matrix))
      warn(np + "/matrix", "is not a translation, rotation and scale (it shears or projects); drawn as it is");
    if (member(node, "skin") == nullptr) continue;
    check_reference(node, "skin", root, "skins", np, warn);
    if (!has_mesh) {
      warn(np + "/skin", "a skin without a mesh to pose");
    } else if (!mesh_is_skinned(root, *mesh)) {
      warn(np, "its skin poses a mesh without JOINTS_0 and WEIGHTS_0");
    }
    const auto skin = index(node, "skin");
    if (!skin || *skin >= count(root, "skins")) continue;
    const json* joints = member(root["skins"][*skin], "joints");
    for (const auto& scene : scenes) {
      if (!scene.contains(n) || joints == nullptr || !joints->is_array()) continue;
      if (std::any_of(joints->begin(), joints->end(), [&](const json& j) { return !index(&j) || !scene.contains(*index(&j)); }))
        warn(np, "its skin's joints are not in the scene that shows it");
    }
  }
}

// The output's type follows the path, its count the input's (three values a key for a cubic spline).
void check_animation_output(const json& root, const json& sampler, const std::string& cp, const std::string& path, const Warner& warn) {
  const auto input = index(sampler, "input"), output = index(sampler, "output");
  const std::size_t accessors = count(root, "accessors");
  if (!input || !output || *input >= accessors || *output >= accessors) return;
  const json& in = root["accessors"][*input];
  const json& out = root["accessors"][*output];
  const std::string type = text(out, "type");
  const std::size_t component = index(out, "componentType").value_or(0);
  const bool normalized = out.value("normalized", false);
  const bool ok = path == "translation" || path == "scale" ? type == "VEC3" && component == 5126
                  : path == "rotation"                     ? type == "VEC4" && (component == 5126 || (normalized && component != 5125))
                  : path == "weights"                      ? type == "SCALAR" && (component == 5126 || (normalized && component != 5125))
                                                           : true;
  if (!ok) warn(cp + "/sampler", "its output's type does not suit the path '" + path + "'");
  // Weights have one value a key for each morph target, which the count alone cannot tell.
  const std::size_t per_key = text(sampler, "interpolation") == "CUBICSPLINE" ? 3 : 1;
  const std::size_t keys = index(in, "count").value_or(0);
  if (path != "weights" && index(out, "count").value_or(0) != keys * per_key)
    warn(cp + "/sampler", "its output has " + std::to_string(index(out, "count").value_or(0)) + " values for " + std::to_string(keys) + " keys");
}

void check_animations(const json& root, const Warner& warn) {
  const json* animations = member(root, "animations");
  if (animations == nullptr || !animations->is_array()) return;
  for (std::size_t a = 0; a < animations->size(); ++a) {
    const json& animation = (*animations)[a];
    const std::string ap = "/animations/" + std::to_string(a);
    require(animation, "channels", ap, warn);
    require(animation, "samplers", ap, warn);
    const json* samplers = member(animation, "samplers");
    const std::size_t sampler_count = samplers != nullptr && samplers->is_array() ? samplers->size() : 0;
    for (std::size_t s = 0; s < sampler_count; ++s) {
      const json& sampler = (*samplers)[s];
      const std::string sp = ap + "/samplers/" + std::to_string(s);
      require(sampler, "input", sp, warn);
      require(sampler, "output", sp, warn);
      check_reference(sampler, "input", root, "accessors", sp, warn);
      check_reference(sampler, "output", root, "accessors", sp, warn);
      const std::string interpolation = text(sampler, "interpolation");
      for (const char* end : {"input", "output"}) {
        const auto i = index(sampler, end);
        if (!i || *i >= count(root, "accessors")) continue;
        const json& accessor = root["accessors"][*i];
        if (const auto view = index(accessor, "bufferView"); view && *view < count(root, "bufferViews") && member(root["bufferViews"][*view], "byteStride"))
          warn(sp + "/" + end, "its bufferView has a byteStride, which animation data may not");
        if (std::string(end) == "input") {
          if (text(accessor, "type") != "SCALAR" || index(accessor, "componentType") != std::size_t{5126})
            warn(sp + "/input", "key times must be SCALAR FLOAT");
          if (member(accessor, "min") == nullptr || member(accessor, "max") == nullptr) warn(sp + "/input", "key times need min and max");
          if (interpolation == "CUBICSPLINE" && index(accessor, "count").value_or(0) < 2) warn(sp + "/input", "a cubic spline needs 2 keys or more");
        }
      }
    }
    const json* channels = member(animation, "channels");
    if (channels == nullptr || !channels->is_array()) continue;
    std::map<std::pair<std::size_t, std::string>, std::string> targets;  // to the first channel's target
    for (std::size_t c = 0; c < channels->size(); ++c) {
      const json& channel = (*channels)[c];
      const std::string cp = ap + "/channels/" + std::to_string(c);
      require(channel, "sampler", cp, warn);
      require(channel, "target", cp, warn);
      if (const json* sampler = member(channel, "sampler"); sampler != nullptr && (!index(sampler) || *index(sampler) >= sampler_count))
        warn(cp + "/sampler", "refers to sampler " + sampler->dump() + ", which does not exist");
      const json* target = member(channel, "target");
      if (target == nullptr) continue;
      require(*target, "path", cp + "/target", warn);
      check_reference(*target, "node", root, "nodes", cp + "/target", warn);
      const std::string path = text(*target, "path");
      const auto node = index(*target, "node");
      if (!node || *node >= count(root, "nodes")) continue;
      if (const auto [first, fresh] = targets.try_emplace({*node, path}, cp + "/target"); !fresh)
        warn(first->second, "channel " + std::to_string(c) + " animates the same node and path");
      const json& target_node = root["nodes"][*node];
      if (path != "weights" && placed_by_matrix(target_node)) warn(cp + "/target", "animates a node placed by a matrix");
      if (path == "weights" && morph_targets(root, target_node) == 0) warn(cp + "/target", "animates weights of a node without morph targets");
      if (const auto s = index(channel, "sampler"); s && *s < sampler_count) check_animation_output(root, (*samplers)[*s], cp, path, warn);
    }
  }
}

}  // namespace

void warn_of_rig_faults(const json& root, const Warner& warn) {
  check_nodes(root, warn);
  check_skins(root, warn);
  check_animations(root, warn);
}

}  // namespace sks::gltf
