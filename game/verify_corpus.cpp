#include "game/verify_corpus.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <span>
#include <stdexcept>
#include <thread>

#include "engine/core/content_hash.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/session_input.hpp"

namespace sks::game {

namespace fs = std::filesystem;

std::optional<Shard> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) return std::nullopt;
  const auto number = [](const std::string& digits) -> std::optional<unsigned> {
    if (digits.empty() || digits.size() > 5 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    return static_cast<unsigned>(std::stoul(digits));
  };
  const std::optional<unsigned> index = number(text.substr(0, slash));
  const std::optional<unsigned> count = number(text.substr(slash + 1));
  if (!index || !count || *count == 0 || *count > 10000 || *index == 0 || *index > *count) return std::nullopt;
  return Shard{*index, *count};
}

std::vector<fs::path> expand_journal_paths(const std::vector<std::string>& named) {
  std::vector<fs::path> paths;
  for (const std::string& name : named) {
    std::error_code error;
    if (!fs::is_directory(name, error)) {
      paths.emplace_back(name);
      continue;
    }
    std::vector<fs::path> found;
    for (auto it = fs::recursive_directory_iterator(name, fs::directory_options::skip_permission_denied, error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
      if (it->path().extension() == ".ssrec" && it->is_regular_file(error)) found.push_back(it->path());
    }
    if (error) throw std::runtime_error(name + ": " + error.message());
    if (found.empty()) throw std::runtime_error(name + ": holds no journals (.ssrec)");
    std::sort(found.begin(), found.end());
    paths.insert(paths.end(), found.begin(), found.end());
  }
  return paths;
}

bool in_shard(const fs::path& path, const Shard& shard) {
  const std::string name = path.lexically_normal().generic_string();
  const std::uint64_t hash =
      content_hash(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(name.data()), name.size()));
  return hash % shard.count == shard.index - 1;
}

namespace {

JournalVerdict judge(const fs::path& path, const ProgressCallback& progress) {
  JournalVerdict verdict;
  verdict.path = path;
  const SessionInput input = load_session_input(path.string());
  if (!input.journal) {
    verdict.message = path.string() + ": " + (input.capture ? "a pen capture" : "a script") +
                      " has no recorded hashes to verify; record it first (sketchstage record)";
    return verdict;
  }
  Simulation simulation = make_session_simulation(input);
  const VerifyReport report = verify_journal(*input.journal, simulation, progress);
  verdict.ticks_verified = report.ticks_verified;
  verdict.final_hash = report.final_hash;
  if (report.divergence) {
    verdict.outcome = JournalVerdict::Outcome::diverged;
    verdict.message = path.string() + ": " + describe(*report.divergence);
  } else if (input.journal->damage) {
    verdict.outcome = JournalVerdict::Outcome::damaged;
    verdict.message = journal::describe_damage(*input.journal, path.string());
  } else {
    verdict.outcome = JournalVerdict::Outcome::passed;
  }
  return verdict;
}

}  // namespace

JournalVerdict verify_one_journal(const fs::path& path, const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  JournalVerdict verdict;
  try {
    verdict = judge(path, progress);
  } catch (const std::exception& e) {
    // Readers name the file first; a message that does not is given its name.
    const std::string what = e.what();
    verdict = JournalVerdict();
    verdict.path = path;
    verdict.message = what.starts_with(path.string()) ? what : path.string() + ": " + what;
  }
  verdict.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return verdict;
}

std::vector<JournalVerdict> verify_journals(const std::vector<fs::path>& paths, unsigned jobs,
                                            const std::function<void(const JournalVerdict&)>& on_verdict) {
  std::vector<JournalVerdict> verdicts(paths.size());
  std::vector<bool> done(paths.size(), false);
  std::mutex mutex;
  std::condition_variable finished;
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < paths.size(); i = next++) {
      JournalVerdict verdict = verify_one_journal(paths[i]);
      const std::lock_guard lock(mutex);
      verdicts[i] = std::move(verdict);
      done[i] = true;
      finished.notify_one();
    }
  };
  std::vector<std::jthread> workers;
  const std::size_t thread_count = std::min<std::size_t>(std::max(jobs, 1u), paths.size());
  for (std::size_t t = 0; t < thread_count; ++t) workers.emplace_back(work);
  for (std::size_t reported = 0; reported < paths.size(); ++reported) {
    std::unique_lock lock(mutex);
    finished.wait(lock, [&] { return done[reported]; });
    lock.unlock();
    if (on_verdict) on_verdict(verdicts[reported]);
  }
  return verdicts;
}

}  // namespace sks::game
