#pragma once
// Where sessions are kept when the user names no file: $XDG_DATA_HOME/sketchstage/sessions, or
// ~/.local/share/sketchstage/sessions (the XDG base-directory default).

#include <filesystem>

namespace sks::game {

std::filesystem::path sessions_folder();
// A new, not yet existing journal path in sessions_folder(), named by local date and time.
std::filesystem::path new_session_path();

}  // namespace sks::game
