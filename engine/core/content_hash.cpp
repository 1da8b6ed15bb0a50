#include "engine/core/content_hash.hpp"

#include <xxhash.h>

namespace sks {

std::uint64_t content_hash(std::span<const std::uint8_t> bytes) { return XXH64(bytes.data(), bytes.size(), 0); }

}  // namespace sks
