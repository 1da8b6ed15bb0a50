// Any bytes given as JSON-lines strokes (training data, or strokes to classify): a
// GestureFileError naming the line, or strokes, never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "systems/recognition/labelled_strokes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const bool require_label : {true, false}) {
    try {
      sks::recognition::parse_labelled_strokes(text, "fuzz.jsonl", require_label);
    } catch (const sks::recognition::GestureFileError&) {
    }
  }
  return 0;
}
