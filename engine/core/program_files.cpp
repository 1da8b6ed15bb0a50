#include "engine/core/program_files.hpp"

#include <cstdlib>
#include <stdexcept>

namespace sks {

namespace fs = std::filesystem;

fs::path program_path() {
  std::error_code error;
  fs::path path = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : path;
}

std::vector<fs::path> program_file_candidates(std::string_view folder, std::string_view relative) {
  std::vector<fs::path> paths;
  if (folder == data_folder) {
    if (const char* named = std::getenv("SKETCHSTAGE_DATA_DIR"); named != nullptr && *named != '\0')
      paths.push_back(fs::path(named) / relative);
  }
  const fs::path program = program_path();
  if (program.empty()) return paths;
  // bin/ of an install is one folder down from its prefix; a build tree's programs are one to
  // three (game/, tests/game/, tools/bench/).
  fs::path above = program.parent_path();
  for (int up = 0; up < 3 && above.has_parent_path() && above != above.root_path(); ++up) {
    above = above.parent_path();
    paths.push_back(above / folder / relative);
  }
  return paths;
}

std::optional<fs::path> find_program_file(std::string_view folder, std::string_view relative) {
  for (const fs::path& path : program_file_candidates(folder, relative)) {
    std::error_code error;
    if (fs::exists(path, error)) return path;
  }
  return std::nullopt;
}

std::vector<std::string> module_folders() {
#ifdef SKETCHSTAGE_LIBRARY_ARCHITECTURE
  return {"lib/" SKETCHSTAGE_LIBRARY_ARCHITECTURE "/sketchstage", "lib/sketchstage"};
#else
  return {"lib/sketchstage"};
#endif
}

fs::path data_file(std::string_view relative) {
  if (std::optional<fs::path> found = find_program_file(data_folder, relative)) return *found;
  std::string looked;
  for (const fs::path& path : program_file_candidates(data_folder, relative))
    looked += (looked.empty() ? "" : ", ") + path.string();
  throw std::runtime_error("sketchstage's " + std::string(relative) + " is not installed (looked for " +
                           (looked.empty() ? std::string("it beside the program, which /proc does not name") : looked) +
                           "); set SKETCHSTAGE_DATA_DIR to the folder that holds it");
}

}  // namespace sks
