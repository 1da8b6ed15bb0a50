#pragma once
// Appends a session to a journal as it happens. Events reach it through InputGate (it is the
// gate's recorder); the state hash of each tick closes that tick. A chunk is written and flushed
// at least once a second of ticks and at every pen or mouse release (and the live loop flushes it
// at least once a wall-clock second, however few ticks that had), so a crash loses at most the
// last second of input. The file is created new: an existing file is never overwritten. A write
// that fails (a full disk) throws once and stops the writer: the file keeps its complete chunks,
// later events and ticks are dropped, and failure() says what happened, so that a live session
// can go on unrecorded and say so.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "engine/ecs/state_hash.hpp"
#include "engine/input/input_gate.hpp"
#include "engine/journal/journal_format.hpp"

namespace sks::journal {

struct JournalWriterOptions {
  std::uint32_t max_chunk_ticks = 60;
  bool sync_to_disk = true;  // fdatasync each chunk: survives a machine crash, not only a process crash
};

// A journal whose first `ticks` ticks are complete in the file, ending with a whole chunk: a
// recovered session's copy, which the session goes on writing.
struct ContinuedJournal {
  std::uint32_t ticks = 0;
};

class JournalWriter final : public input::InputRecorder {
 public:
  // Throws std::runtime_error naming the file if it exists or cannot be created.
  JournalWriter(const std::filesystem::path& path, const JournalHeader& header, JournalWriterOptions options = {});
  // Appends to an existing journal; throws std::runtime_error naming the file if it cannot be opened.
  JournalWriter(const std::filesystem::path& path, ContinuedJournal continued, JournalWriterOptions options = {});
  ~JournalWriter() override;
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  void record_events(std::uint32_t tick, std::span<const input::InputEvent> events) override;
  void end_tick(std::uint32_t tick, const ecs::StateHash& hash);
  // Writes the open chunk; the writer stays usable.
  void flush();
  void close();

  std::uint64_t bytes_written() const { return bytes_written_; }
  std::uint32_t ticks_written() const { return ticks_written_; }
  // Why the writer stopped ("PATH: cannot write the journal: No space left on device"); empty
  // while it records.
  const std::string& failure() const { return failure_; }

 private:
  void open_file(int flags, const char* what);
  void start_chunk(std::uint32_t tick, const ecs::StateHash& hash);
  void write_bytes(std::span<const std::uint8_t> bytes);
  bool same_parts(const ecs::StateHash& hash) const;
  [[noreturn]] void stop(std::string why);

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  JournalWriterOptions options_;
  Chunk chunk_;
  bool chunk_open_ = false;
  bool release_seen_ = false;
  std::uint64_t bytes_written_ = 0;
  std::uint32_t ticks_written_ = 0;
  std::string failure_;
};

}  // namespace sks::journal
