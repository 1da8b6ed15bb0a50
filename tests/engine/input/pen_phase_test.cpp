#include "engine/input/pen_phase.hpp"

#include <gtest/gtest.h>

namespace sks::input {
namespace {

InputEvent event(EventKind kind, std::uint8_t pen_flags = 0, MouseButton button = MouseButton::left) {
  InputEvent e;
  e.kind = kind;
  e.pen_flags = pen_flags;
  e.button = static_cast<std::uint8_t>(button);
  e.x = 256 * 12;
  e.y = 256 * 34 + 128;
  return e;
}

TEST(PenPhase, PenAndLeftButtonPressDragAndRelease) {
  EXPECT_EQ(pen_phase(event(EventKind::pen_down)), PenPhase::press);
  EXPECT_EQ(pen_phase(event(EventKind::pen_move)), PenPhase::drag);
  EXPECT_EQ(pen_phase(event(EventKind::pen_up)), PenPhase::release);
  EXPECT_EQ(pen_phase(event(EventKind::pen_leave)), PenPhase::release) << "leaving range ends a stroke";
  EXPECT_EQ(pen_phase(event(EventKind::pen_hover)), PenPhase::none);
  EXPECT_EQ(pen_phase(event(EventKind::mouse_down)), PenPhase::press);
  EXPECT_EQ(pen_phase(event(EventKind::mouse_move)), PenPhase::drag);
  EXPECT_EQ(pen_phase(event(EventKind::mouse_up)), PenPhase::release);
  EXPECT_EQ(pen_phase(event(EventKind::mouse_down, 0, MouseButton::right)), PenPhase::none);
  EXPECT_EQ(pen_phase(event(EventKind::mouse_up, 0, MouseButton::middle)), PenPhase::none);
  EXPECT_EQ(pen_phase(event(EventKind::key_down)), PenPhase::none);
}

TEST(PenPhase, TheEraserPressesForStrokesButNotForTheTip) {
  const InputEvent eraser_down = event(EventKind::pen_down, pen_flag::eraser);
  EXPECT_TRUE(uses_eraser(eraser_down));
  EXPECT_EQ(pen_phase(eraser_down), PenPhase::press);
  EXPECT_EQ(tip_phase(eraser_down), PenPhase::none);
  EXPECT_EQ(tip_phase(event(EventKind::pen_down, pen_flag::tip)), PenPhase::press);
  EXPECT_EQ(tip_phase(event(EventKind::pen_up, pen_flag::eraser)), PenPhase::release) << "a release ends whatever was going on";
  EXPECT_FALSE(uses_eraser(event(EventKind::mouse_down, pen_flag::eraser))) << "a mouse has no eraser";
}

TEST(PenPhase, ThePositionIsInCanvasPixels) {
  EXPECT_EQ(pen_position(event(EventKind::pen_move)), glm::vec2(12.0f, 34.5f));
}

}  // namespace
}  // namespace sks::input
