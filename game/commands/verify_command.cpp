#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <thread>

#include "engine/core/atomic_file.hpp"
#include "engine/core/hex.hpp"
#include "game/commands/commands.hpp"
#include "game/junit_report.hpp"
#include "game/progress_bar.hpp"
#include "game/verify_corpus.hpp"

namespace sks::game {

namespace {

// One journal, as verify has always said it: the result on stdout, a fault on stderr.
int verify_single(const std::string& input_path) {
  ProgressBar progress("verify");
  const JournalVerdict verdict =
      verify_one_journal(input_path, [&](std::uint32_t done, std::uint32_t total) { progress.update(done, total); });
  using Outcome = JournalVerdict::Outcome;
  if (verdict.outcome == Outcome::passed || verdict.outcome == Outcome::damaged) {
    std::printf("verified %u %sticks, final hash %s\n", verdict.ticks_verified,
                verdict.outcome == Outcome::damaged ? "intact " : "", hex64(verdict.final_hash).c_str());
    std::fflush(stdout);
  }
  if (verdict.outcome == Outcome::passed) return 0;
  std::fprintf(stderr, "sketchstage: %s\n", verdict.message.c_str());
  return 1;
}

bool is_corpus(const VerifyOptions& options) {
  std::error_code error;
  return options.paths.size() > 1 || !options.junit_path.empty() || !options.shard.empty() ||
         std::filesystem::is_directory(options.paths.front(), error);
}

// One line a journal as each is done, in the order named: results on stdout, faults on stderr.
void say(const JournalVerdict& verdict) {
  if (verdict.outcome == JournalVerdict::Outcome::passed) {
    std::printf("%s: verified %u ticks, final hash %s\n", verdict.path.c_str(), verdict.ticks_verified,
                hex64(verdict.final_hash).c_str());
    std::fflush(stdout);
  } else {
    std::fprintf(stderr, "sketchstage: %s\n", verdict.message.c_str());
  }
}

int verify_corpus(const VerifyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // The report is refused before the work, not after an hour of it.
  if (!options.junit_path.empty()) check_can_save(options.junit_path);
  std::vector<std::filesystem::path> paths;
  try {
    paths = expand_journal_paths(options.paths);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "sketchstage: %s\n", e.what());
    return 2;
  }
  const std::size_t named = paths.size();
  std::string shard_words;
  if (!options.shard.empty()) {
    const Shard shard = *parse_shard(options.shard);
    std::erase_if(paths, [&](const std::filesystem::path& path) { return !in_shard(path, shard); });
    shard_words = "shard " + options.shard + ": ";
  }
  const unsigned jobs = options.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : options.jobs;
  const std::vector<JournalVerdict> verdicts = verify_journals(paths, jobs, say);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t passed = static_cast<std::size_t>(std::count_if(
      verdicts.begin(), verdicts.end(), [](const JournalVerdict& v) { return v.outcome == JournalVerdict::Outcome::passed; }));
  std::printf("%sverified %zu of %zu journals (%zu named), %zu failed, in %.2f s on %u job%s\n", shard_words.c_str(), passed,
              paths.size(), named, paths.size() - passed, seconds, jobs, jobs == 1 ? "" : "s");
  if (!options.junit_path.empty()) {
    const std::string xml = junit_report(verdicts, seconds);
    write_file_atomically(options.junit_path, std::span(reinterpret_cast<const std::uint8_t*>(xml.data()), xml.size()));
  }
  return passed == paths.size() ? 0 : 1;
}

}  // namespace

int run_verify(const VerifyOptions& options) {
  return is_corpus(options) ? verify_corpus(options) : verify_single(options.paths.front());
}

}  // namespace sks::game
