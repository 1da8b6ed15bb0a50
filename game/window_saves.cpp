#include "game/window_saves.hpp"

#include <cstdio>
#include <exception>
#include <utility>

namespace sks::game {

WindowSaves::WindowSaves(std::filesystem::path target, SaveActions actions, WindowNotices& notices)
    : target_(std::move(target)), actions_(std::move(actions)), notices_(notices), saved_(actions_.state()) {
  try {
    actions_.check(target_);
  } catch (const std::exception& e) {
    notices_.say(std::string("Ctrl+S will not save: ") + e.what() + " (start with --save FILE)");
  }
}

// A failed save is said and the session goes on: its journal still holds everything.
void WindowSaves::save() {
  try {
    const std::string state = actions_.state();
    actions_.write(target_);
    saved_ = state;
    notices_.say("saved " + target_.string());
  } catch (const std::exception& e) {
    notices_.say(std::string("not saved: ") + e.what());
  }
}

void WindowSaves::keep_unsaved(const std::filesystem::path& kept, const char* what) const {
  if (actions_.state() == saved_) return;
  try {
    actions_.write(kept);
    std::fprintf(stderr, "%s: the changes since the last save are kept in %s (open it with sketchstage %s %s)\n", what, kept.c_str(), what,
                 kept.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: the changes since the last save could not be kept (%s); the session's journal still holds them\n", what, e.what());
  }
}

std::filesystem::path unsaved_path(const std::filesystem::path& journal_path, const std::string& extension) {
  std::filesystem::path kept = journal_path;
  kept.replace_filename(journal_path.stem().string() + "-unsaved" + extension);
  return kept;
}

}  // namespace sks::game
