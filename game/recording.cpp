#include "game/recording.hpp"

#include <filesystem>
#include <stdexcept>

#include "engine/core/atomic_file.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/journal/journal_writer.hpp"
#include "game/session.hpp"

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
  const std::filesystem::path temp = temporary_sibling(out_path);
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
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
  return summary;
}

}  // namespace sks::game
