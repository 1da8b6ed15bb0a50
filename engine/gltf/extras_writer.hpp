#pragma once
// Writes values into nodes' `extras` of an existing glTF and changes nothing else: the file's JSON
// is edited in place (key order kept) and, for a GLB, its binary chunks are kept byte for byte,
// so a scene made in Blender goes on opening there with its edits. The file is replaced by a
// temporary file and rename, never half-written.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace sks::gltf {

struct ExtrasEdit {
  std::uint32_t node = 0;  // index in the file's `nodes`
  std::string key;         // the member of the node's `extras` to set
  std::string json_value;  // its new value, as JSON text
};

// Reads `source`, applies the edits and writes `target` (which may be `source`). A target in
// another folder gets copies of the files the scene refers to beside it (scene_files.hpp). The
// target's extension picks the container: a .glb name writes GLB (a .gltf's first buffer file
// becomes its BIN chunk), a .gltf name writes JSON (a GLB's BIN chunk becomes NAME.bin beside
// it). Throws GltfError naming the file and the JSON pointer of the fault, before anything is
// written.
void write_extras(const std::filesystem::path& source, const std::filesystem::path& target,
                  const std::vector<ExtrasEdit>& edits);
// The same for `source`'s content as `bytes` (nodes added to it in memory, mesh_adder.hpp):
// `source` names it in messages, and its folder is where the files it refers to are.
void write_extras(const std::filesystem::path& source, std::span<const std::uint8_t> bytes, const std::filesystem::path& target,
                  const std::vector<ExtrasEdit>& edits);

}  // namespace sks::gltf
