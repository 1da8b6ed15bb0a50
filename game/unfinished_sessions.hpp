#pragma once
// A live studio session keeps a marker beside its journal (FILE.ssrec.open, holding its process
// id) while it runs and removes it when it closes. A marker whose process is gone means the
// session ended without closing (a crash, a kill, a power cut). Its journal holds everything up to
// its last written chunk, and the next `sketchstage studio` offers to recover it.

#include <filesystem>
#include <vector>

namespace sks::game {

class OpenSessionMarker {
 public:
  // Throws std::runtime_error naming the file when the marker cannot be written.
  explicit OpenSessionMarker(const std::filesystem::path& journal_path);
  ~OpenSessionMarker();
  OpenSessionMarker(const OpenSessionMarker&) = delete;
  OpenSessionMarker& operator=(const OpenSessionMarker&) = delete;

 private:
  std::filesystem::path path_;
};

std::filesystem::path marker_path(const std::filesystem::path& journal_path);

// Journals in `folder` whose marker's process is gone, newest first.
std::vector<std::filesystem::path> find_unfinished_sessions(const std::filesystem::path& folder);

// Forgets that the session was unfinished (its journal stays): it is not offered again.
void dismiss_unfinished_session(const std::filesystem::path& journal_path);

}  // namespace sks::game
