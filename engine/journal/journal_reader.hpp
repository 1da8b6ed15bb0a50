#pragma once
// Reads a journal. A torn or corrupt file gives every complete chunk before the damage and says
// where the damage starts; only a bad header makes the file unreadable (JournalError).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/input/input_track.hpp"
#include "engine/journal/journal_format.hpp"

namespace sks::journal {

class JournalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct JournalDamage {
  std::uint64_t offset = 0;       // first byte that is not part of a complete chunk
  std::size_t chunk_index = 0;    // chunks[0, chunk_index) are intact
  std::string reason;
};

struct JournalContents {
  JournalHeader header;
  std::vector<Chunk> chunks;
  std::optional<JournalDamage> damage;
  std::uint64_t file_size = 0;

  std::uint32_t tick_count() const;
  input::InputTrack to_track() const;
};

// `name` names the file in messages.
JournalContents read_journal(std::span<const std::uint8_t> bytes, const std::string& name);
JournalContents load_journal(const std::filesystem::path& path);

// "FILE: damaged at byte N (chunk K): reason; ticks 0..T are intact"
std::string describe_damage(const JournalContents& contents, const std::string& name);

// True when the file starts with the journal magic (anything else is treated as a script).
bool looks_like_journal(std::span<const std::uint8_t> bytes);

}  // namespace sks::journal
