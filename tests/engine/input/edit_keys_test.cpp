#include "engine/input/edit_keys.hpp"

#include <gtest/gtest.h>

namespace sks::input {
namespace {

InputEvent key_down(std::int32_t key, std::uint8_t mods = 0) {
  InputEvent e;
  e.kind = EventKind::key_down;
  e.key = key;
  e.mods = mods;
  return e;
}

TEST(EditKeys, CtrlZUndoesAndCtrlShiftZOrCtrlYRedoes) {
  EXPECT_EQ(edit_key(key_down('Z', key_mod::ctrl)), EditKey::undo);
  EXPECT_EQ(edit_key(key_down('Z', key_mod::ctrl | key_mod::shift)), EditKey::redo);
  EXPECT_EQ(edit_key(key_down('Y', key_mod::ctrl)), EditKey::redo);
  EXPECT_EQ(edit_key(key_down('Z', key_mod::ctrl | key_mod::alt)), EditKey::undo) << "other modifiers do not matter";
}

TEST(EditKeys, EscapeCancelsUnlessCtrlIsHeld) {
  EXPECT_EQ(edit_key(key_down(key::escape)), EditKey::cancel);
  EXPECT_EQ(edit_key(key_down(key::escape, key_mod::shift)), EditKey::cancel);
  EXPECT_EQ(edit_key(key_down(key::escape, key_mod::ctrl)), EditKey::none);
}

TEST(EditKeys, PlainLettersReleasesAndOtherKeysAreNone) {
  EXPECT_EQ(edit_key(key_down('Z')), EditKey::none) << "Z alone is a letter";
  EXPECT_EQ(edit_key(key_down('Y')), EditKey::none);
  EXPECT_EQ(edit_key(key_down('S', key_mod::ctrl)), EditKey::none);
  InputEvent up = key_down('Z', key_mod::ctrl);
  up.kind = EventKind::key_up;
  EXPECT_EQ(edit_key(up), EditKey::none) << "only presses act";
}

}  // namespace
}  // namespace sks::input
