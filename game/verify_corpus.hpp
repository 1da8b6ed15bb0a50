#pragma once
// Many journals verified in one process (`sketchstage verify FILE... --jobs N --shard K/N`): the
// files named and the journals in the folders named, split stably across CI machines, verified
// N at a time, each given a verdict that names the first divergent tick and component.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/sim/verify.hpp"

namespace sks::game {

struct Shard {
  unsigned index = 1;  // 1 to count
  unsigned count = 1;
};

// "K/N" with 1 <= K <= N <= 10000, or nullopt.
std::optional<Shard> parse_shard(const std::string& text);

// The files named, and for each folder named the .ssrec files under it (recursively), in path
// order within it. Throws std::runtime_error "FOLDER: holds no journals (.ssrec)" for a folder
// without one.
std::vector<std::filesystem::path> expand_journal_paths(const std::vector<std::string>& named);

// Whether `path` falls in `shard`: by a hash of the path as named (the folder named joined with
// the file's path under it), so adding a file to a corpus moves no other file to another shard.
bool in_shard(const std::filesystem::path& path, const Shard& shard);

struct JournalVerdict {
  enum class Outcome { passed, diverged, damaged, unreadable };
  std::filesystem::path path;
  Outcome outcome = Outcome::unreadable;
  std::uint32_t ticks_verified = 0;
  std::uint64_t final_hash = 0;
  std::string message;  // for all but passed: what is wrong, naming the file first
  double seconds = 0;
};

// Verifies one journal; never throws (a file that cannot be read is `unreadable`).
JournalVerdict verify_one_journal(const std::filesystem::path& path, const ProgressCallback& progress = {});

// Verifies every path on `jobs` threads; `on_verdict` is called on the calling thread for each
// verdict in the order of `paths`, each as soon as it and those before it are done.
std::vector<JournalVerdict> verify_journals(const std::vector<std::filesystem::path>& paths, unsigned jobs,
                                            const std::function<void(const JournalVerdict&)>& on_verdict = {});

}  // namespace sks::game
