#pragma once
// Reading one element of a field out of a raw report: little-endian bit order as USB HID packs it,
// sign-extended when the field's logical minimum is negative (as hid-core's snto32 does). Elements
// wider than 32 bits (vendor blobs) are not values; they read as their low 32 bits.

#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>

#include "engine/hid/report_layout.hpp"

namespace sks::hid {

// Bits [bit_offset, bit_offset + bit_size) of `bytes`, bit 0 being the low bit of byte 0; nullopt
// when they run past the end.
inline std::optional<std::uint32_t> read_bits(std::span<const std::uint8_t> bytes, std::uint64_t bit_offset, std::uint32_t bit_size) {
  if (bit_size == 0) return 0u;
  const std::uint32_t width = bit_size > 32 ? 32 : bit_size;
  if (bit_offset + width > static_cast<std::uint64_t>(bytes.size()) * 8u) return std::nullopt;
  std::uint64_t acc = 0;
  const std::size_t first = static_cast<std::size_t>(bit_offset / 8);
  const std::uint32_t shift = static_cast<std::uint32_t>(bit_offset % 8);
  // Eight bytes at once where the report holds them (the shift and width fit in 40 bits).
  if constexpr (std::endian::native == std::endian::little) {
    if (first + 8 <= bytes.size()) {
      std::memcpy(&acc, bytes.data() + first, 8);
      acc >>= shift;
      return static_cast<std::uint32_t>(width == 32 ? acc & 0xffffffffu : acc & ((1ull << width) - 1));
    }
  }
  const std::size_t last = static_cast<std::size_t>((bit_offset + width - 1) / 8);
  for (std::size_t i = last + 1; i-- > first;) acc = (acc << 8) | bytes[i];
  acc >>= shift;
  return static_cast<std::uint32_t>(width == 32 ? acc & 0xffffffffu : acc & ((1ull << width) - 1));
}

// Element `element` of `field` in a report whose first byte is the report ID when `with_id`.
inline std::optional<std::int64_t> field_value(const Field& field, std::span<const std::uint8_t> report, bool with_id,
                                               std::uint32_t element = 0) {
  if (element >= field.count) return std::nullopt;
  const std::uint64_t offset = (with_id ? 8u : 0u) + field.bit_offset + static_cast<std::uint64_t>(element) * field.bit_size;
  const std::optional<std::uint32_t> raw = read_bits(report, offset, field.bit_size);
  if (!raw) return std::nullopt;
  const std::uint32_t width = field.bit_size > 32 ? 32 : field.bit_size;
  if (field.is_signed() && width > 0 && width < 64 && ((*raw >> (width - 1)) & 1u))
    return static_cast<std::int64_t>(*raw) - (static_cast<std::int64_t>(1) << width);
  return static_cast<std::int64_t>(*raw);
}

}  // namespace sks::hid
