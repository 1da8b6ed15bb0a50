#include <cstdio>

#include "engine/core/hex.hpp"
#include "engine/sim/verify.hpp"
#include "game/commands/commands.hpp"
#include "game/progress_bar.hpp"
#include "game/session.hpp"
#include "game/session_input.hpp"

namespace sks::game {

int run_verify(const std::string& input_path) {
  const SessionInput input = load_session_input(input_path);
  if (!input.journal) {
    std::fprintf(stderr, "%s: %s has no recorded hashes to verify; record it first (sketchstage record)\n",
                 input_path.c_str(), input.capture ? "a pen capture" : "a script");
    return 1;
  }
  Simulation simulation = make_session_simulation(input);
  ProgressBar progress("verify");
  const VerifyReport report = verify_journal(*input.journal, simulation,
                                             [&](std::uint32_t done, std::uint32_t total) { progress.update(done, total); });
  if (report.divergence) {
    std::printf("%s: %s\n", input_path.c_str(), describe(*report.divergence).c_str());
    return 1;
  }
  if (input.journal->damage) {
    // The summary of what was checked on stdout, the fault on stderr as one line, like every fault.
    std::printf("verified %u intact ticks, final hash %s\n", report.ticks_verified, hex64(report.final_hash).c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "sketchstage: %s\n", journal::describe_damage(*input.journal, input_path).c_str());
    return 1;
  }
  std::printf("verified %u ticks, final hash %s\n", report.ticks_verified, hex64(report.final_hash).c_str());
  return 0;
}

}  // namespace sks::game
