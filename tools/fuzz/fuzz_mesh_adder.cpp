// Any file as `site add` gets it (engine/gltf/mesh_adder.hpp): a building is either refused with a
// GltfError, or added so that the file reads again as JSON (or a GLB whose JSON does) with one more
// node, in its scene.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256 * 1024) return 0;
  const std::span<const std::uint8_t> bytes(data, size);
  sks::gltf::AddedNode added;
  try {
    added = sks::gltf::with_mesh_node(bytes, "fuzz.gltf", triangle());
  } catch (const sks::gltf::GltfError&) {
    return 0;
  }
  std::string json_text;
  if (sks::gltf::looks_like_glb(added.bytes)) json_text = std::string(sks::gltf::split_glb(added.bytes, "out.glb").json);
  else json_text.assign(added.bytes.begin(), added.bytes.end());
  while (!json_text.empty() && (json_text.back() == ' ' || json_text.back() == '\0')) json_text.pop_back();
  require(nlohmann::ordered_json::accept(json_text));
  const nlohmann::ordered_json root = nlohmann::ordered_json::parse(json_text);
  require(root["nodes"].size() == added.node + 1);
  return 0;
}
