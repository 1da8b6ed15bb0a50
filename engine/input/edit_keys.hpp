#pragma once
// The keys every mode reads alike, decoded in one place: Ctrl+Z undoes, Ctrl+Shift+Z or Ctrl+Y
// redoes, Escape (without Ctrl) cancels what is going on or deselects. What each does is the
// mode's: the drawing's edit history, the studio's operations, the presentation's operators.

#include <cstdint>

#include "engine/input/event.hpp"
#include "engine/input/keys.hpp"

namespace sks::input {

enum class EditKey : std::uint8_t { none, undo, redo, cancel };

inline EditKey edit_key(const InputEvent& e) {
  if (e.kind != EventKind::key_down) return EditKey::none;
  const bool ctrl = (e.mods & key_mod::ctrl) != 0, shift = (e.mods & key_mod::shift) != 0;
  if (!ctrl) return e.key == key::escape ? EditKey::cancel : EditKey::none;
  if (e.key == 'Z') return shift ? EditKey::redo : EditKey::undo;
  return e.key == 'Y' ? EditKey::redo : EditKey::none;
}

}  // namespace sks::input
