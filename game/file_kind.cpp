#include "game/file_kind.hpp"

#include <algorithm>
#include <string_view>

namespace sks::game {

namespace {

bool starts_with(std::span<const std::uint8_t> bytes, std::string_view magic) {
  return bytes.size() >= magic.size() && std::equal(magic.begin(), magic.end(), bytes.begin(),
                                                    [](char m, std::uint8_t b) { return static_cast<std::uint8_t>(m) == b; });
}

// The JSON's first kilobytes mention `word`: enough for the formats that name themselves first.
bool json_mentions(std::span<const std::uint8_t> bytes, std::string_view word) {
  const std::string_view head(reinterpret_cast<const char*>(bytes.data()), std::min<std::size_t>(bytes.size(), 4096));
  return head.find(word) != std::string_view::npos;
}

}  // namespace

std::string other_file_kind(std::span<const std::uint8_t> bytes) {
  if (starts_with(bytes, "glTF")) return "a GLB scene (open it with sketchstage present)";
  if (starts_with(bytes, "\x89PNG")) return "a PNG image";
  if (starts_with(bytes, "\x76\x2f\x31\x01")) return "an OpenEXR image";
  std::size_t first = 0;
  while (first < bytes.size() && (bytes[first] == ' ' || bytes[first] == '\n' || bytes[first] == '\r' || bytes[first] == '\t')) ++first;
  if (first >= bytes.size() || bytes[first] != '{') return {};
  if (json_mentions(bytes, "\"sketchstage-gestures\"")) return "a gesture set (use it with sketchstage gestures classify)";
  // Before "skeleton": a glTF's skins have skeletons too.
  if (json_mentions(bytes, "\"asset\"")) return "a glTF scene (open it with sketchstage present)";
  if (json_mentions(bytes, "\"skeleton\"")) return "a contour document (open it with sketchstage studio)";
  return "a JSON file";
}

}  // namespace sks::game
