#pragma once
// Recovering a session from its journal after a crash: the session it started as (a studio's
// document, a presentation's scene), then every intact tick replayed with its recorded state hash
// checked, so the recovered state is the one the user had, or recovery says why not.

#include <cstdint>
#include <filesystem>
#include <string>

#include "engine/journal/journal_format.hpp"
#include "engine/sim/simulation.hpp"
#include "engine/sim/verify.hpp"

namespace sks::game {

struct RecoveredSession {
  Simulation simulation;
  journal::JournalHeader header;
  std::uint32_t ticks = 0;
  std::uint64_t intact_bytes = 0;  // the journal up to its last complete chunk
  std::string lost;                // what the damage at the end cost, "" when the journal was whole
};

// Throws std::runtime_error naming the journal when it is not a studio journal, its starting
// document is missing or changed, or its replay differs from the recorded hashes.
RecoveredSession recover_studio(const std::filesystem::path& journal_path, const ProgressCallback& progress = {});

// The same for a presentation: its scene must be there and unchanged.
RecoveredSession recover_presentation(const std::filesystem::path& journal_path, const ProgressCallback& progress = {});

using Recovery = RecoveredSession (*)(const std::filesystem::path&, const ProgressCallback&);

// `recover` (recover_studio, recover_presentation) with a progress bar on stderr, and a warning
// there for what the damage at the journal's end cost.
RecoveredSession recover_on_terminal(Recovery recover, const std::filesystem::path& journal_path);

// A copy of the journal's intact part beside it (NAME-recovered.ssrec, numbered if taken), for the
// recovered session to go on writing; the original is left as it was.
std::filesystem::path copy_for_continuing(const std::filesystem::path& journal_path, std::uint64_t intact_bytes);

}  // namespace sks::game
