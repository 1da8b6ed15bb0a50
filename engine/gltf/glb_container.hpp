#pragma once
// The GLB container (glTF 2.0 binary): a 12-byte header, a JSON chunk, then at most one BIN
// chunk and chunks of other types. Split with every length checked against the file, so that a
// torn or forged container is refused here with its byte offset before any parser sees it.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sks::gltf {

struct GlbParts {
  std::string_view json;              // the JSON chunk's text, its padding included
  std::span<const std::uint8_t> bin;  // the BIN chunk's data; empty when there is none
  std::span<const std::uint8_t> after_json;  // every chunk after the JSON one, as stored
  std::size_t ignored_after = 0;             // bytes past the header's stated length
};

// True when the bytes start with the GLB magic "glTF".
bool looks_like_glb(std::span<const std::uint8_t> bytes);

// Throws GltfError naming `file` and the byte offset of the fault.
GlbParts split_glb(std::span<const std::uint8_t> bytes, const std::string& file);

// A GLB's JSON chunk without the spaces that pad it to 4 bytes (join_glb pads it again).
inline std::string_view unpadded_json(std::string_view json) {
  while (!json.empty() && (json.back() == ' ' || json.back() == '\0')) json.remove_suffix(1);
  return json;
}

// A container with `json` (padded with spaces to 4 bytes) followed by `after_json` unchanged.
std::vector<std::uint8_t> join_glb(std::string_view json, std::span<const std::uint8_t> after_json);

}  // namespace sks::gltf
