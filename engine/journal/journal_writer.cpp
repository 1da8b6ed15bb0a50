#include "engine/journal/journal_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

namespace sks::journal {

namespace {
bool is_release(input::EventKind kind) {
  return kind == input::EventKind::pen_up || kind == input::EventKind::mouse_up;
}
}  // namespace

JournalWriter::JournalWriter(const std::filesystem::path& path, const JournalHeader& header, JournalWriterOptions options)
    : path_(path), options_(options) {
  open_file(O_CREAT | O_EXCL, "create");
  write_bytes(encode_header(header));
  std::fflush(file_);
}

JournalWriter::JournalWriter(const std::filesystem::path& path, ContinuedJournal continued, JournalWriterOptions options)
    : path_(path), options_(options) {
  open_file(O_APPEND, "append to");
  ticks_written_ = continued.ticks;
  std::error_code error;
  bytes_written_ = std::filesystem::file_size(path, error);
}

void JournalWriter::open_file(int flags, const char* what) {
  if (options_.max_chunk_ticks == 0 || options_.max_chunk_ticks > max_chunk_ticks)
    throw std::invalid_argument("journal chunk length must be 1 to " + std::to_string(max_chunk_ticks) + " ticks");
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | flags, 0644);
  if (fd < 0) throw std::runtime_error(path_.string() + ": cannot " + what + " the journal: " + std::strerror(errno));
  file_ = ::fdopen(fd, (flags & O_APPEND) != 0 ? "ab" : "wb");
  if (file_ == nullptr) {
    ::close(fd);
    throw std::runtime_error(path_.string() + ": cannot open the journal for writing");
  }
}

JournalWriter::~JournalWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; close() reported nothing we could act on here.
  }
}

void JournalWriter::stop(std::string why) {
  failure_ = std::move(why);
  chunk_open_ = false;
  release_seen_ = false;
  chunk_.events.clear();
  throw std::runtime_error(failure_);
}

void JournalWriter::record_events(std::uint32_t tick, std::span<const input::InputEvent> events) {
  (void)tick;
  if (!failure_.empty()) return;
  for (const input::InputEvent& e : events) {
    chunk_.events.push_back(e);
    if (is_release(e.kind)) release_seen_ = true;
  }
}

bool JournalWriter::same_parts(const ecs::StateHash& hash) const {
  if (hash.parts.size() != chunk_.part_ids.size()) return false;
  for (std::size_t i = 0; i < hash.parts.size(); ++i)
    if (hash.parts[i].id != chunk_.part_ids[i]) return false;
  return true;
}

void JournalWriter::start_chunk(std::uint32_t tick, const ecs::StateHash& hash) {
  chunk_.first_tick = tick;
  chunk_.tick_count = 0;
  chunk_.part_ids.clear();
  for (const ecs::StateHashPart& part : hash.parts) chunk_.part_ids.push_back(part.id);
  chunk_.tick_hashes.clear();
  chunk_.part_fragments.clear();
  chunk_open_ = true;
}

void JournalWriter::end_tick(std::uint32_t tick, const ecs::StateHash& hash) {
  if (file_ == nullptr) throw std::logic_error(path_.string() + ": journal already closed");
  if (!failure_.empty()) return;
  if (chunk_open_ && !same_parts(hash)) {
    // A new component pool appeared: its chunk must list it. This tick's events move along.
    std::vector<input::InputEvent> this_tick;
    while (!chunk_.events.empty() && chunk_.events.back().tick == tick) {
      this_tick.insert(this_tick.begin(), chunk_.events.back());
      chunk_.events.pop_back();
    }
    flush();
    chunk_.events = std::move(this_tick);
    for (const input::InputEvent& e : chunk_.events) release_seen_ = release_seen_ || is_release(e.kind);
  }
  if (!chunk_open_) start_chunk(tick, hash);
  if (tick != chunk_.first_tick + chunk_.tick_count)
    throw std::logic_error("journal ticks must be consecutive: got " + std::to_string(tick) + " after " +
                           std::to_string(chunk_.first_tick + chunk_.tick_count - 1));
  chunk_.tick_hashes.push_back(hash.combined);
  for (const ecs::StateHashPart& part : hash.parts) chunk_.part_fragments.push_back(hash_fragment(part.hash));
  ++chunk_.tick_count;
  if (chunk_.tick_count >= options_.max_chunk_ticks || release_seen_) flush();
}

void JournalWriter::flush() {
  if (file_ == nullptr || !failure_.empty() || !chunk_open_ || chunk_.tick_count == 0) return;
  write_bytes(encode_chunk(chunk_));
  if (std::fflush(file_) != 0) stop(path_.string() + ": cannot write the journal: " + std::strerror(errno));
  if (options_.sync_to_disk) ::fdatasync(::fileno(file_));
  ticks_written_ += chunk_.tick_count;
  chunk_open_ = false;
  release_seen_ = false;
  chunk_.events.clear();
}

void JournalWriter::close() {
  if (file_ == nullptr) return;
  if (!failure_.empty()) {
    // Said when it stopped; what the file holds stays as it is.
    std::fclose(file_);
    file_ = nullptr;
    return;
  }
  flush();
  ::fdatasync(::fileno(file_));  // once at the end even when chunks were not synced one by one
  const bool failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed) throw std::runtime_error(path_.string() + ": error closing the journal");
}

void JournalWriter::write_bytes(std::span<const std::uint8_t> bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    stop(path_.string() + ": cannot write the journal: " + std::strerror(errno));
  bytes_written_ += bytes.size();
}

}  // namespace sks::journal
