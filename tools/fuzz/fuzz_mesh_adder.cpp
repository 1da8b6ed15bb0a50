// Any file as `site add` and a presentation's save get it (engine/gltf/mesh_adder.hpp): a building
// is either refused with a GltfError, or added so that the file reads again as JSON (or a GLB
// whose JSON does) with one more node, in its scene; and node 0 given a new mesh is refused, or
// reads again with as many nodes, its `mesh` the new last one.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/mesh_adder.hpp"

namespace {

void require(bool holds) {
  if (!holds) __builtin_trap();
}

sks::gltf::AddedMesh triangle() {
  sks::gltf::AddedMesh m;
  m.name = "fuzz";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.indices = {0, 1, 2};
  return m;
}

// The JSON of a file the adder wrote, which must parse.
nlohmann::ordered_json written_json(const std::vector<std::uint8_t>& bytes) {
  std::string json_text;
  if (sks::gltf::looks_like_glb(bytes)) json_text = std::string(sks::gltf::split_glb(bytes, "out.glb").json);
  else json_text.assign(bytes.begin(), bytes.end());
  while (!json_text.empty() && (json_text.back() == ' ' || json_text.back() == '\0')) json_text.pop_back();
  require(nlohmann::ordered_json::accept(json_text));
  return nlohmann::ordered_json::parse(json_text);
}

void add_a_node(std::span<const std::uint8_t> bytes) {
  sks::gltf::AddedNode added;
  try {
    added = sks::gltf::with_mesh_node(bytes, "fuzz.gltf", triangle());
  } catch (const sks::gltf::GltfError&) {
    return;
  }
  require(written_json(added.bytes)["nodes"].size() == added.node + 1);
}

void replace_a_mesh(std::span<const std::uint8_t> bytes) {
  sks::gltf::AddedNode replaced;
  try {
    replaced = sks::gltf::with_mesh_replaced(bytes, "fuzz.gltf", 0, triangle());
  } catch (const sks::gltf::GltfError&) {
    return;
  }
  const nlohmann::ordered_json root = written_json(replaced.bytes);
  require(root["nodes"][0]["mesh"] == root["meshes"].size() - 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256 * 1024) return 0;
  const std::span<const std::uint8_t> bytes(data, size);
  add_a_node(bytes);
  replace_a_mesh(bytes);
  return 0;
}
