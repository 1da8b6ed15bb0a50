#pragma once
// Saving from a live window, alike in the studio and the presentation: the target is checked as
// the window opens (and the window says at once when Ctrl+S could not save there), Ctrl+S says its
// result on the HUD and stderr, and closing with changes since the last save keeps them beside
// the journal and says where.

#include <filesystem>
#include <functional>
#include <string>

#include "game/window_notices.hpp"

namespace sks::game {

struct SaveActions {
  std::function<void(const std::filesystem::path&)> write;  // the document or scene, to that file
  std::function<std::string()> state;                        // what a save keeps, to compare
  std::function<void(const std::filesystem::path&)> check;   // throws when a file could not be saved there
};

class WindowSaves {
 public:
  WindowSaves(std::filesystem::path target, SaveActions actions, WindowNotices& notices);

  // Ctrl+S.
  void save();
  // When the window has closed: changes since the last save (or the opening) are written to
  // `kept`; `what` names the command in the line that says so.
  void keep_unsaved(const std::filesystem::path& kept, const char* what) const;

 private:
  std::filesystem::path target_;
  SaveActions actions_;
  WindowNotices& notices_;
  std::string saved_;
};

// JOURNAL-unsaved.EXT beside the journal.
std::filesystem::path unsaved_path(const std::filesystem::path& journal_path, const std::string& extension);

}  // namespace sks::game
