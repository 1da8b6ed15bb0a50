#pragma once
// The journal (.ssrec) in memory, and its encoding (docs/journal-format.md):
//   file   = magic[8] u32:header_size header u64:checksum  chunk*
//   chunk  = u32:"SSCK" u32:payload_size payload u64:checksum
//   payload: varint first_tick, tick_count, part_count, part ids..., event_count, events...,
//            then per tick: u64 state hash and a u16 fragment of each part's hash.
// Checksums are XXH64 of everything before them in the frame. Events are delta-coded against the
// previous event of the chunk, so each chunk decodes on its own.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/input/event.hpp"

namespace sks::journal {

inline constexpr std::array<std::uint8_t, 8> file_magic{'S', 'S', 'R', 'E', 'C', 0x1A, '\n', 0};
inline constexpr std::uint32_t chunk_magic = 0x4B435353u;  // "SSCK" little-endian
inline constexpr std::uint16_t format_version = 1;
inline constexpr std::size_t max_text_length = 4096;
inline constexpr std::uint32_t max_chunk_ticks = 1u << 16;
inline constexpr std::uint32_t max_chunk_payload = 64u << 20;
inline constexpr std::size_t max_parts = 1024;

struct JournalHeader {
  std::uint16_t version = format_version;
  std::uint16_t tick_rate = 60;
  std::string mode = "draw";
  std::string engine_version;
  std::string build;   // compiler and flags of the recording build, for messages
  std::string scene;   // document or scene the session started from; empty for a blank canvas
  std::uint64_t scene_hash = 0;
  std::uint64_t seed = 0;
  std::string source;  // what made it: "live", or the script it was recorded from
};

struct Chunk {
  std::uint32_t first_tick = 0;
  std::uint32_t tick_count = 0;
  std::vector<std::uint16_t> part_ids;
  std::vector<input::InputEvent> events;
  std::vector<std::uint64_t> tick_hashes;      // tick_count values
  std::vector<std::uint16_t> part_fragments;   // tick_count * part_ids.size(), tick-major
};

inline std::uint16_t hash_fragment(std::uint64_t part_hash) { return static_cast<std::uint16_t>(part_hash >> 48); }

std::vector<std::uint8_t> encode_header(const JournalHeader& header);
std::vector<std::uint8_t> encode_chunk(const Chunk& chunk);

// Decoders take the frame's bytes and its offset in the file; they throw DecodeError.
// decode_header returns the header and sets `size` to the bytes its frame used.
JournalHeader decode_header(std::span<const std::uint8_t> bytes, std::size_t& size);
// Decodes the chunk frame at the start of `bytes`; sets `size` to the frame's length.
Chunk decode_chunk(std::span<const std::uint8_t> bytes, std::uint64_t file_offset, std::size_t& size);

}  // namespace sks::journal
