#include "game/user_data.hpp"

#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <string>

namespace sks::game {

std::filesystem::path sessions_folder() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg != nullptr && *xdg == '/')
    return std::filesystem::path(xdg) / "sketchstage" / "sessions";
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0')
    throw std::runtime_error("neither XDG_DATA_HOME nor HOME is set: give a journal file with --record");
  return std::filesystem::path(home) / ".local" / "share" / "sketchstage" / "sessions";
}

std::filesystem::path new_session_path(const std::string& kind) {
  const std::filesystem::path folder = sessions_folder();
  std::filesystem::create_directories(folder);
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  for (int n = 0; n < 1000; ++n) {
    const std::string suffix = n == 0 ? "" : "-" + std::to_string(n);
    const std::filesystem::path candidate = folder / (kind + "-" + std::string(stamp) + suffix + ".ssrec");
    if (!std::filesystem::exists(candidate)) return candidate;
  }
  throw std::runtime_error(folder.string() + ": cannot find a free session file name");
}

}  // namespace sks::game
