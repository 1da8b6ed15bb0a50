#include "engine/gltf/glb_container.hpp"


#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

constexpr std::uint32_t magic = 0x46546C67;       // "glTF"
constexpr std::uint32_t chunk_json = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t chunk_bin = 0x004E4942;   // "BIN\0"
constexpr std::size_t header_size = 12;
constexpr std::size_t chunk_header_size = 8;

std::uint32_t read_u32(std::span<const std::uint8_t> bytes, std::size_t at) {
  return static_cast<std::uint32_t>(bytes[at]) | static_cast<std::uint32_t>(bytes[at + 1]) << 8 |
         static_cast<std::uint32_t>(bytes[at + 2]) << 16 | static_cast<std::uint32_t>(bytes[at + 3]) << 24;
}

void append_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

std::string at_byte(std::size_t offset) { return "byte " + std::to_string(offset); }

}  // namespace

bool looks_like_glb(std::span<const std::uint8_t> bytes) { return bytes.size() >= 4 && read_u32(bytes, 0) == magic; }

GlbParts split_glb(std::span<const std::uint8_t> bytes, const std::string& file) {
  if (bytes.size() < header_size) fail(file, at_byte(0), "shorter than the 12-byte GLB header");
  if (read_u32(bytes, 0) != magic) fail(file, at_byte(0), "not a GLB file (no glTF magic)");
  const std::uint32_t version = read_u32(bytes, 4);
  if (version != 2) fail(file, at_byte(4), "GLB version " + std::to_string(version) + ", only 2 is read");
  const std::uint32_t length = read_u32(bytes, 8);
  if (length > bytes.size() || length < header_size)
    fail(file, at_byte(8), "the header says " + std::to_string(length) + " bytes, the file has " + std::to_string(bytes.size()));

  GlbParts parts;
  // Bytes past the stated length belong to no chunk (the validator warns, and so does the loader).
  parts.ignored_after = bytes.size() - length;
  bytes = bytes.first(length);
  std::size_t at = header_size;
  bool first = true;
  bool seen_bin = false;
  while (at < bytes.size()) {
    if (bytes.size() - at < chunk_header_size) fail(file, at_byte(at), "truncated chunk header");
    const std::uint32_t chunk_length = read_u32(bytes, at);
    const std::uint32_t type = read_u32(bytes, at + 4);
    const std::size_t data = at + chunk_header_size;
    if (chunk_length > bytes.size() - data)
      fail(file, at_byte(at), "chunk of " + std::to_string(chunk_length) + " bytes runs past the end of the file");
    // Chunks start on 4-byte boundaries so that the BIN chunk's accessors stay aligned.
    if (chunk_length % 4 != 0) fail(file, at_byte(at), "chunk length " + std::to_string(chunk_length) + " is not a multiple of 4");
    const std::span<const std::uint8_t> payload = bytes.subspan(data, chunk_length);
    if (first) {
      if (type != chunk_json) fail(file, at_byte(at + 4), "the first chunk is not JSON");
      if (chunk_length == 0) fail(file, at_byte(at), "empty JSON chunk");
      if (chunk_length >= 3 && payload[0] == 0xEF && payload[1] == 0xBB && payload[2] == 0xBF)
        fail(file, at_byte(data), "the JSON chunk starts with a byte-order mark");
      parts.json = std::string_view(reinterpret_cast<const char*>(payload.data()), payload.size());
      parts.after_json = bytes.subspan(data + chunk_length);
      first = false;
    } else if (type == chunk_json) {
      fail(file, at_byte(at + 4), "a second JSON chunk");
    } else if (type == chunk_bin) {
      if (seen_bin) fail(file, at_byte(at + 4), "a second BIN chunk");
      if (at != header_size + chunk_header_size + parts.json.size())
        fail(file, at_byte(at + 4), "the BIN chunk does not follow the JSON chunk");
      parts.bin = payload;
      seen_bin = true;
    }
    at = data + chunk_length;
  }
  if (first) fail(file, at_byte(header_size), "no JSON chunk");
  return parts;
}

std::vector<std::uint8_t> join_glb(std::string_view json, std::span<const std::uint8_t> after_json) {
  const std::size_t padded = (json.size() + 3) / 4 * 4;
  std::vector<std::uint8_t> out;
  out.reserve(header_size + chunk_header_size + padded + after_json.size());
  append_u32(out, magic);
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(header_size + chunk_header_size + padded + after_json.size()));
  append_u32(out, static_cast<std::uint32_t>(padded));
  append_u32(out, chunk_json);
  out.insert(out.end(), json.begin(), json.end());
  out.resize(header_size + chunk_header_size + padded, static_cast<std::uint8_t>(' '));
  out.insert(out.end(), after_json.begin(), after_json.end());
  return out;
}

}  // namespace sks::gltf
