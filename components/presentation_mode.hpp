#pragma once
// The presentation's state machine, a singleton (docs/presentation.md has the table): what the
// presenter is doing, what the last gesture was, and the operators applied so far, for undo.

#include <cstdint>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "components/component_ids.hpp"
#include "components/building.hpp"
#include "engine/ecs/entity.hpp"

namespace sks {

enum class PresentationState : std::uint8_t {
  viewing = 0,     // nothing selected: taps and loops select, chevrons walk
  sketch = 1,      // a building selected: strokes deform it
  inflation = 2,   // a building selected, strokes across its outline inflate or deflate it
  camera_move = 3, // moving to another viewpoint; strokes wait
  automatic_layout = 4,
  design = 5,      // a top view of the ground: the studio's operators shape a new footprint
};

const char* state_name(PresentationState state);

// One operator as applied: undo sets `before` back, redo `after` again.
struct AppliedOperator {
  ecs::Entity building;
  BuildingDeformation before;
  BuildingDeformation after;

  static constexpr auto fields() { return std::make_tuple(&AppliedOperator::building, &AppliedOperator::before, &AppliedOperator::after); }
};

struct PresentationMode {
  static constexpr std::uint16_t component_id = component_ids::presentation_mode;
  static constexpr const char* component_name = "PresentationMode";

  PresentationState state = PresentationState::viewing;
  PresentationState after_move = PresentationState::viewing;  // what a camera move returns to
  std::uint32_t strokes_done = 0;  // strokes of a lower sequence have been dispatched
  std::string last_gesture;        // name, or "tap"
  bool last_accepted = false;
  std::string feedback;            // what the HUD says about the last stroke or key
  std::uint32_t feedback_tick = 0; // when it said it: the HUD shows it for a few seconds
  std::vector<AppliedOperator> history;
  std::uint32_t undone = 0;        // operators at the end of history that are undone

  static constexpr auto fields() {
    return std::make_tuple(&PresentationMode::state, &PresentationMode::after_move, &PresentationMode::strokes_done,
                           &PresentationMode::last_gesture, &PresentationMode::last_accepted, &PresentationMode::feedback, &PresentationMode::feedback_tick,
                           &PresentationMode::history, &PresentationMode::undone);
  }
};

// What the HUD says about the last stroke or key, and when (tick) it said it: it shows it a few seconds.
inline void give_feedback(PresentationMode& mode, std::string text, std::uint64_t tick) {
  mode.feedback = std::move(text);
  mode.feedback_tick = static_cast<std::uint32_t>(tick);
}

inline const char* state_name(PresentationState state) {
  switch (state) {
    case PresentationState::viewing: return "viewing";
    case PresentationState::sketch: return "sketch";
    case PresentationState::inflation: return "inflation";
    case PresentationState::camera_move: return "camera move";
    case PresentationState::automatic_layout: return "automatic layout";
    case PresentationState::design: return "design";
  }
  return "?";
}

}  // namespace sks
