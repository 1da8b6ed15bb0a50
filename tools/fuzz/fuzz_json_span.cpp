// Any JSON text as a save edits it (engine/gltf/json_span.hpp): every object's members and every
// array's elements are found where the parser finds them, and setting a member of the document
// gives JSON that parses, holds the new value and keeps every other member. Text that is not
// JSON is not the locator's business (a save has parsed the file first).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/gltf/json_span.hpp"

namespace {

using nlohmann::ordered_json;
using sks::gltf::JsonSpan;

void require(bool holds) {
  if (!holds) __builtin_trap();
}

// The spans agree with the parsed value, all the way down.
void walk(std::string_view text, JsonSpan span, const ordered_json& value, int depth) {
  require(ordered_json::parse(text.substr(span.begin, span.end - span.begin)) == value);
  if (depth > 8) return;
  if (value.is_object()) {
    for (const auto& [key, member] : value.items()) {
      const auto found = sks::gltf::find_member(text, span, key);
      // Keys are compared as written: one written with escapes is not found by its plain name
      // (a save then refuses with a message, it writes nothing wrong).
      if (!found) {
        require(text.find('\\') != std::string_view::npos);
        continue;
      }
      walk(text, *found, member, depth + 1);
    }
  } else if (value.is_array()) {
    const auto elements = sks::gltf::array_elements(text, span);
    require(elements.size() == value.size());
    for (std::size_t i = 0; i < elements.size(); ++i) walk(text, elements[i], value[i], depth + 1);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (!ordered_json::accept(text)) return 0;
  const ordered_json value = ordered_json::parse(text);
  const JsonSpan doc = sks::gltf::document_span(text);
  walk(text, doc, value, 0);
  if (!value.is_object()) return 0;
  const std::string edited = sks::gltf::with_member(text, doc, "sketchstage_fuzz", "{\"a\": [1, 2]}");
  const ordered_json after = ordered_json::parse(edited);
  require(after["sketchstage_fuzz"] == ordered_json::parse("{\"a\": [1, 2]}"));
  for (const auto& [key, member] : value.items())
    if (key != "sketchstage_fuzz") require(after.contains(key) && after[key] == member);
  return 0;
}
