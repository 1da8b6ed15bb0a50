#pragma once
// Replays a journal's input through a fresh Simulation and compares the state hash of every tick
// with the recorded one. On the first difference it names the tick and the parts of the state
// (components) whose hash fragments differ.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/journal/journal_reader.hpp"
#include "engine/sim/simulation.hpp"

namespace sks {

struct Divergence {
  std::uint32_t tick = 0;
  std::uint64_t recorded_hash = 0;
  std::uint64_t replayed_hash = 0;
  std::vector<std::string> differing_parts;  // component names; empty if only the combined hash differs
};

struct VerifyReport {
  std::uint32_t ticks_verified = 0;
  std::uint64_t final_hash = 0;
  std::optional<Divergence> divergence;
};

using ProgressCallback = std::function<void(std::uint32_t done, std::uint32_t total)>;

// `simulation` must be freshly made with the journal's seed; it is advanced through the journal.
VerifyReport verify_journal(const journal::JournalContents& journal, Simulation& simulation,
                            const ProgressCallback& progress = {});

std::string describe(const Divergence& divergence);

}  // namespace sks
