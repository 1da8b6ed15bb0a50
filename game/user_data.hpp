#pragma once
// Where sessions are kept when the user names no file: $XDG_DATA_HOME/sketchstage/sessions, or
// ~/.local/share/sketchstage/sessions (the XDG base-directory default).

#include <filesystem>
#include <string>

namespace sks::game {

std::filesystem::path sessions_folder();
// A new, not yet existing journal path in sessions_folder(), named by the session's kind ("draw",
// "studio") and the local date and time.
std::filesystem::path new_session_path(const std::string& kind = "draw");

}  // namespace sks::game
