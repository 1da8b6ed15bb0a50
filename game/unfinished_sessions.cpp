#include "game/unfinished_sessions.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <unistd.h>

#include "engine/core/atomic_file.hpp"

namespace sks::game {

namespace {

constexpr const char* marker_suffix = ".open";

// A process id is reused once its process is gone: only a live sketchstage counts.
bool session_process_alive(long pid) {
  if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM)) return false;
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  return !comm || (std::getline(comm, name) && name.rfind("sketchstage", 0) == 0);
}

long marker_pid(const std::filesystem::path& marker) {
  std::ifstream in(marker);
  long pid = 0;
  in >> pid;
  return in ? pid : 0;
}

}  // namespace

std::filesystem::path marker_path(const std::filesystem::path& journal_path) {
  std::filesystem::path marker = journal_path;
  marker += marker_suffix;
  return marker;
}

OpenSessionMarker::OpenSessionMarker(const std::filesystem::path& journal_path) : path_(marker_path(journal_path)) {
  const std::string pid = std::to_string(::getpid()) + "\n";
  write_file_atomically(path_, std::span(reinterpret_cast<const std::uint8_t*>(pid.data()), pid.size()));
}

OpenSessionMarker::~OpenSessionMarker() {
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

std::vector<std::filesystem::path> find_unfinished_sessions(const std::filesystem::path& folder) {
  std::vector<std::pair<std::filesystem::file_time_type, std::filesystem::path>> found;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::filesystem::path& marker = entry.path();
    if (marker.extension() != marker_suffix) continue;
    std::filesystem::path journal = marker;
    journal.replace_extension();
    if (!std::filesystem::exists(journal) || session_process_alive(marker_pid(marker))) continue;
    found.emplace_back(std::filesystem::last_write_time(journal, error), journal);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::filesystem::path> journals;
  for (auto& [time, journal] : found) journals.push_back(std::move(journal));
  return journals;
}

void dismiss_unfinished_session(const std::filesystem::path& journal_path) {
  std::error_code ignored;
  std::filesystem::remove(marker_path(journal_path), ignored);
}

}  // namespace sks::game
