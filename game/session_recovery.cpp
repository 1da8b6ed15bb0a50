#include "game/session_recovery.hpp"

#include <cstdio>
#include <span>
#include <stdexcept>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/journal/journal_reader.hpp"
#include "game/presentation/presentation_session.hpp"
#include "game/progress_bar.hpp"
#include "game/session_modes.hpp"
#include "game/studio/studio_session.hpp"

namespace sks::game {

namespace {

RecoveredSession recover(const std::filesystem::path& journal_path, const SessionMode& expected, const ProgressCallback& progress) {
  const journal::JournalContents contents = journal::load_journal(journal_path);
  if (contents.header.mode != expected.name)
    throw std::runtime_error(journal_path.string() + ": a '" + contents.header.mode + "' session, not a " + expected.kind +
                             " one: replay it with sketchstage replay");
  RecoveredSession recovered{expected.start(contents.header, journal_path.string()), contents.header, 0, contents.file_size, ""};
  const VerifyReport report = verify_journal(contents, recovered.simulation, progress);
  if (report.divergence)
    throw std::runtime_error(journal_path.string() + ": cannot be recovered on this build: " + describe(*report.divergence));
  recovered.ticks = report.ticks_verified;
  if (contents.damage) {
    recovered.intact_bytes = contents.damage->offset;
    recovered.lost = journal::describe_damage(contents, journal_path.string());
  }
  return recovered;
}

}  // namespace

RecoveredSession recover_studio(const std::filesystem::path& journal_path, const ProgressCallback& progress) {
  return recover(journal_path, session_mode(studio_mode, journal_path.string()), progress);
}

RecoveredSession recover_presentation(const std::filesystem::path& journal_path, const ProgressCallback& progress) {
  return recover(journal_path, session_mode(presentation_mode, journal_path.string()), progress);
}

RecoveredSession recover_on_terminal(Recovery recover, const std::filesystem::path& journal_path) {
  ProgressBar progress("recover");
  RecoveredSession recovered = recover(journal_path, [&](std::uint32_t done, std::uint32_t total) { progress.update(done, total); });
  if (!recovered.lost.empty()) std::fprintf(stderr, "warning: %s\n", recovered.lost.c_str());
  return recovered;
}

std::filesystem::path copy_for_continuing(const std::filesystem::path& journal_path, std::uint64_t intact_bytes) {
  const std::vector<std::uint8_t> bytes = read_whole_file(journal_path);
  if (intact_bytes > bytes.size()) throw std::runtime_error(journal_path.string() + ": shorter than when it was read");
  std::filesystem::path copy;
  for (int n = 0;; ++n) {
    copy = journal_path.parent_path() /
           (journal_path.stem().string() + "-recovered" + (n == 0 ? "" : "-" + std::to_string(n)) + ".ssrec");
    if (!std::filesystem::exists(copy)) break;
    if (n == 999) throw std::runtime_error(journal_path.parent_path().string() + ": no free name for the recovered journal");
  }
  write_file_atomically(copy, std::span(bytes.data(), static_cast<std::size_t>(intact_bytes)));
  return copy;
}

}  // namespace sks::game
