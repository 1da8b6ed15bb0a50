// Any bytes given as a contour document: a DocumentError or a document whose contour is
// extracted, never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "systems/studio/contour_document.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;  // keeps each run short; the reader's own bounds are tested
  try {
    sks::contour::parse_document(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const sks::contour::DocumentError&) {
  }
  return 0;
}
