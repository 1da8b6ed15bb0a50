#pragma once
// Whole-file writes that never leave a partial file over a good one: the bytes go to a temporary
// file beside the target, are flushed to disk, and the temporary is renamed over the target.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace sks {

// Throws std::runtime_error naming the file and the system's reason; the target is untouched then.
void write_file_atomically(const std::filesystem::path& target, std::span<const std::uint8_t> bytes);

// Throws std::runtime_error naming the file when it cannot be opened or read.
std::vector<std::uint8_t> read_whole_file(const std::filesystem::path& path);

// Throws std::runtime_error naming `folder` and the system's reason unless a file can be created
// in it now (a temporary one, removed at once): what a save there needs, asked before the work.
void check_folder_writable(const std::filesystem::path& folder);

// Throws std::runtime_error "TARGET: why" when a file could not be saved as `target`: its folder
// missing, not a folder or not writable, or the name taken by a folder.
void check_can_save(const std::filesystem::path& target);

// Throws std::runtime_error "TARGET: needs about N MB and its folder has M MB free" unless the
// target's file system has `bytes` free for the program (asked before a long write starts).
void check_free_space(const std::filesystem::path& target, std::uint64_t bytes);

// What a failed save leaves, for its message: "the old file is kept" where there was one, else
// "nothing was written". Inline, so that the image codec module, which links no engine code, says
// it in the same words.
inline std::string what_is_kept(const std::filesystem::path& target) {
  std::error_code ignored;
  return std::filesystem::exists(target, ignored) ? "the old file is kept" : "nothing was written";
}

// A temporary path in the target's folder, unique to this process and call.
std::filesystem::path temporary_sibling(const std::filesystem::path& target);

}  // namespace sks
