#pragma once
// Writes values into nodes' `extras` of an existing glTF and changes nothing else: the file's JSON
// is edited in place (key order kept) and, for a GLB, its binary chunks are kept byte for byte,
// so a scene made in Blender goes on opening there with its edits. The file is replaced by a
// temporary file and rename, never half-written.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sks::gltf {

struct ExtrasEdit {
  std::uint32_t node = 0;  // index in the file's `nodes`
  std::string key;         // the member of the node's `extras` to set
  std::string json_value;  // its new value, as JSON text
};

// Reads `source`, applies the edits and writes `target` (which may be `source`). A target in
// another folder is refused when the file refers to external files, which would no longer be
// found. Throws GltfError naming the file and the JSON pointer of the fault.
void write_extras(const std::filesystem::path& source, const std::filesystem::path& target,
                  const std::vector<ExtrasEdit>& edits);

}  // namespace sks::gltf
