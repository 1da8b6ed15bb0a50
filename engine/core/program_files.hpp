#pragma once
// The program's own files, found beside the program and never through a path compiled into it:
// an installed program (PREFIX/bin/sketchstage) reads PREFIX/share/sketchstage and loads modules
// from PREFIX/lib/ARCH/sketchstage (Debian's multiarch folder, "x86_64-linux-gnu", where the build
// knows one) or PREFIX/lib/sketchstage; a build tree has the latter two at its top (share/sketchstage
// a link to the sources' assets/, made when the build is configured), so a program anywhere in
// it finds them one, two or three folders up. SKETCHSTAGE_DATA_DIR names a data folder instead.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sks {

// The running program's own path, or empty where /proc cannot say.
std::filesystem::path program_path();

// The folders that `relative` (inside share/sketchstage or lib/sketchstage, named by `folder`) is
// looked for in, first first.
std::vector<std::filesystem::path> program_file_candidates(std::string_view folder, std::string_view relative);

// The first candidate that exists.
std::optional<std::filesystem::path> find_program_file(std::string_view folder, std::string_view relative);

// A file of share/sketchstage ("gestures/presentation.json"); throws std::runtime_error naming
// where it was looked for when it is not installed.
std::filesystem::path data_file(std::string_view relative);

inline constexpr std::string_view data_folder = "share/sketchstage";
// Where modules may be, first first: lib/ARCH/sketchstage, then lib/sketchstage.
std::vector<std::string> module_folders();

}  // namespace sks
