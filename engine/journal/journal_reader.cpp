#include "engine/journal/journal_reader.hpp"

#include <algorithm>

#include "engine/core/atomic_file.hpp"
#include "engine/journal/byte_io.hpp"

namespace sks::journal {

std::uint32_t JournalContents::tick_count() const {
  return chunks.empty() ? 0 : chunks.back().first_tick + chunks.back().tick_count;
}

input::InputTrack JournalContents::to_track() const {
  input::InputTrack track;
  for (const Chunk& c : chunks) track.events.insert(track.events.end(), c.events.begin(), c.events.end());
  track.tick_count = tick_count();
  return track;
}

bool looks_like_journal(std::span<const std::uint8_t> bytes) {
  return bytes.size() >= file_magic.size() && std::equal(file_magic.begin(), file_magic.end(), bytes.begin());
}

JournalContents read_journal(std::span<const std::uint8_t> bytes, const std::string& name) {
  JournalContents contents;
  contents.file_size = bytes.size();
  std::size_t offset = 0;
  try {
    contents.header = decode_header(bytes, offset);
  } catch (const DecodeError& e) {
    throw JournalError(name + ": unreadable journal header at byte " + std::to_string(e.offset()) + ": " + e.what());
  }
  std::uint32_t next_tick = 0;
  while (offset < bytes.size()) {
    try {
      std::size_t size = 0;
      Chunk chunk = decode_chunk(bytes.subspan(offset), offset, size);
      if (chunk.first_tick != next_tick)
        throw DecodeError(offset, "chunk starts at tick " + std::to_string(chunk.first_tick) + ", expected " +
                                      std::to_string(next_tick));
      next_tick = chunk.first_tick + chunk.tick_count;
      contents.chunks.push_back(std::move(chunk));
      offset += size;
    } catch (const DecodeError& e) {
      contents.damage = JournalDamage{offset, contents.chunks.size(),
                                      std::string(e.what()) + " (at byte " + std::to_string(e.offset()) + ")"};
      break;
    }
  }
  return contents;
}

JournalContents load_journal(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  return read_journal(bytes, path.string());
}

std::string describe_damage(const JournalContents& contents, const std::string& name) {
  if (!contents.damage) return name + ": intact";
  const JournalDamage& d = *contents.damage;
  std::string text = name + ": damaged from byte " + std::to_string(d.offset) + " of " + std::to_string(contents.file_size) +
                     " (chunk " + std::to_string(d.chunk_index) + "): " + d.reason + "; ";
  const std::uint32_t ticks = contents.tick_count();
  text += ticks == 0 ? std::string("no complete tick before it") : "ticks 0.." + std::to_string(ticks - 1) + " are intact";
  return text;
}

}  // namespace sks::journal
