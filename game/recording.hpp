#pragma once
// Runs an input track through a fresh drawing simulation, writing a journal with every tick's
// hash. The journal is written beside `out_path` and renamed over it only when complete.

#include <cstdint>
#include <string>

#include "engine/input/input_track.hpp"
#include "engine/journal/journal_format.hpp"

namespace sks::game {

journal::JournalHeader make_journal_header(const std::string& source, std::uint64_t seed, const std::string& mode = "draw");

struct RecordingSummary {
  std::uint32_t ticks = 0;
  std::uint64_t bytes = 0;
  std::uint64_t final_hash = 0;
};

RecordingSummary record_track(const input::InputTrack& track, const std::string& source, const std::string& out_path);

}  // namespace sks::game
