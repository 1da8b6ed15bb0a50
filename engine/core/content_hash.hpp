#pragma once
// A 64-bit hash of a file's bytes (XXH64), to tell whether a file is still the one a journal
// was recorded from.

#include <cstdint>
#include <span>

namespace sks {

std::uint64_t content_hash(std::span<const std::uint8_t> bytes);

}  // namespace sks
