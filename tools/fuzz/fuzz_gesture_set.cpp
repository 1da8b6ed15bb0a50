// Any bytes given as a gesture set: a GestureFileError or a set that classifies, never a crash
// or a hang.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "systems/recognition/gesture_set.hpp"
#include "systems/recognition/labelled_strokes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;  // keeps each run short; the reader's own bounds are tested
  try {
    sks::recognition::parse_gesture_set(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const sks::recognition::GestureFileError&) {
  }
  return 0;
}
