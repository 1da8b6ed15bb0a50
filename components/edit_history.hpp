#pragma once
// Undo and redo of stroke edits. Undo is an input like any other (Ctrl+Z), so it replays.

#include <cstdint>
#include <tuple>
#include <vector>

#include "components/component_ids.hpp"
#include "engine/ecs/entity.hpp"
#include "components/stroke.hpp"

namespace sks {

enum class EditKind : std::uint8_t { add_stroke = 0, erase_strokes = 1 };

struct EditAction {
  EditKind kind = EditKind::add_stroke;
  std::vector<ecs::Entity> strokes;

  static constexpr auto fields() { return std::make_tuple(&EditAction::kind, &EditAction::strokes); }
};

struct EditHistory {
  static constexpr std::uint16_t component_id = component_ids::edit_history;
  static constexpr const char* component_name = "EditHistory";

  std::vector<EditAction> actions;
  std::uint32_t applied = 0;  // actions[0, applied) are done; the rest can be redone

  static constexpr auto fields() { return std::make_tuple(&EditHistory::actions, &EditHistory::applied); }
};

// The stroke being drawn or the eraser drag in progress.
struct StrokeCapture {
  static constexpr std::uint16_t component_id = component_ids::stroke_capture;
  static constexpr const char* component_name = "StrokeCapture";

  ecs::Entity active = ecs::null_entity;
  StrokeKind kind = StrokeKind::ink;
  std::vector<ecs::Entity> erased;  // strokes this eraser drag has hidden so far
  std::uint32_t next_sequence = 1;

  static constexpr auto fields() {
    return std::make_tuple(&StrokeCapture::active, &StrokeCapture::kind, &StrokeCapture::erased,
                           &StrokeCapture::next_sequence);
  }
};

}  // namespace sks
