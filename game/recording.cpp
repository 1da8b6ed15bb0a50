#include "game/recording.hpp"

#include <filesystem>
#include <stdexcept>

#include "engine/core/atomic_file.hpp"
#include "engine/core/temporary_files.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/journal/journal_writer.hpp"
#include "game/draw/drawing_session.hpp"

namespace sks::game {

namespace {
std::string build_description() {
#if defined(__clang__)
  std::string compiler = "clang " __clang_version__;
#else
  std::string compiler = "g++ " __VERSION__;
#endif
#ifdef NDEBUG
  return compiler + " release";
#else
  return compiler + " debug";
#endif
}

// About what a journal of `track` takes (bytes a tick for its hash, a chunk's share, and bytes an
// event, measured on the shipped sessions with a margin), to refuse before the work a journal the
// disk cannot hold.
std::uint64_t estimated_journal_bytes(const input::InputTrack& track) {
  return 4096 + std::uint64_t{track.tick_count} * 32 + std::uint64_t{track.events.size()} * 16;
}

// A writer's fault names the temporary file; the user asked for `target`.
std::runtime_error naming_target(const std::runtime_error& e, const std::filesystem::path& temp, const std::string& target) {
  std::string message = e.what();
  for (std::size_t at = message.find(temp.string()); at != std::string::npos; at = message.find(temp.string(), at + target.size()))
    message.replace(at, temp.string().size(), target);
  return std::runtime_error(message + "; " + what_is_kept(target));
}

}  // namespace

journal::JournalHeader make_journal_header(const std::string& source, std::uint64_t seed, const std::string& mode) {
  journal::JournalHeader header;
  header.tick_rate = tick_rate;
  header.mode = mode;
  header.engine_version = SKETCHSTAGE_VERSION;
  header.build = build_description();
  header.seed = seed;
  header.source = source;
  return header;
}

RecordingSummary record_track(const input::InputTrack& track, const std::string& source, const std::string& out_path) {
  check_can_save(out_path);
  check_free_space(out_path, estimated_journal_bytes(track));
  const std::filesystem::path temp = temporary_sibling(out_path);
  const RegisteredTemporary registered(temp);
  RecordingSummary summary;
  try {
    journal::JournalWriterOptions options;
    options.sync_to_disk = false;  // one fsync at the end: the file only counts once renamed
    journal::JournalWriter writer(temp, make_journal_header(source, 0), options);
    Simulation simulation = make_drawing_simulation(0);
    TrackPlayer player(simulation, track);
    player.attach_recorder(&writer);
    while (!player.finished()) {
      const std::uint32_t tick = player.step();
      const ecs::StateHash hash = simulation.world().state_hash();
      writer.end_tick(tick, hash);
      summary.final_hash = hash.combined;
    }
    writer.close();
    summary.ticks = track.tick_count;
    summary.bytes = writer.bytes_written();
    std::filesystem::rename(temp, out_path);
  } catch (const std::runtime_error& e) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw naming_target(e, temp, out_path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
  return summary;
}

}  // namespace sks::game
