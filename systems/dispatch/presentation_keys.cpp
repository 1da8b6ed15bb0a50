#include "systems/dispatch/presentation_keys.hpp"

#include "components/building.hpp"
#include "components/ground_design.hpp"
#include "engine/input/edit_keys.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/keys.hpp"
#include "systems/dispatch/design_mode.hpp"
#include "systems/dispatch/presentation_state.hpp"
#include "systems/history/undo_list.hpp"

namespace sks::systems {

namespace {

// The presentation's operators in the one undo mechanism (systems/history/undo_list.hpp). Its
// journals count the undone operators from the end, so the count is turned to `applied` and back.
template <class Step>
const AppliedOperator* step(PresentationMode& mode, Step&& take) {
  auto applied = static_cast<std::uint32_t>(mode.history.size() - mode.undone);
  UndoList<AppliedOperator> operators(mode.history, applied);
  const AppliedOperator* op = take(operators);
  mode.undone = static_cast<std::uint32_t>(mode.history.size()) - applied;
  return op;
}

void undo(ecs::World& world, PresentationMode& mode) {
  const AppliedOperator* op = step(mode, [](UndoList<AppliedOperator>& list) { return list.undo(); });
  if (op == nullptr) return;
  if (Building* b = world.find<Building>(op->building)) b->deformation = op->before;
  dispatch::give_feedback(world, mode, "undone");
}

void redo(ecs::World& world, PresentationMode& mode) {
  const AppliedOperator* op = step(mode, [](UndoList<AppliedOperator>& list) { return list.redo(); });
  if (op == nullptr) return;
  if (Building* b = world.find<Building>(op->building)) b->deformation = op->after;
  dispatch::give_feedback(world, mode, "redone");
}

void toggle_layout(ecs::World& world, PresentationMode& mode) {
  if (dispatch::layout_will_run(world)) {
    dispatch::request_layout(world, LayoutAction::stop);
    mode.state = dispatch::selected_building(world) ? PresentationState::sketch : PresentationState::viewing;
    dispatch::give_feedback(world, mode, "automatic layout stopped");
  } else {
    dispatch::request_layout(world, LayoutAction::start);
    mode.state = PresentationState::automatic_layout;
    dispatch::give_feedback(world, mode, "automatic layout: moving occluders out of the way");
  }
}

bool designing(const ecs::World& world) {
  const GroundDesign* design = world.read_singleton<GroundDesign>();
  return design != nullptr && design->end == DesignEnd::none;
}

// In design mode the studio's own systems take undo and redo (its operators on the footprint).
void apply_design_key(ecs::World& world, PresentationMode& mode, const input::InputEvent& e) {
  const bool ctrl = (e.mods & input::key_mod::ctrl) != 0;
  if (!ctrl && e.key == 'B') dispatch::leave_design(world, mode, true);
  else if (!ctrl && e.key == 'R') dispatch::toggle_profile(world, mode);
  else if (input::edit_key(e) == input::EditKey::cancel) dispatch::leave_design(world, mode, false);
}

void start_design(ecs::World& world, PresentationMode& mode) {
  if (mode.state == PresentationState::camera_move) dispatch::give_feedback(world, mode, "design: wait for the camera to arrive");
  else if (mode.state == PresentationState::automatic_layout) dispatch::give_feedback(world, mode, "design: L stops the automatic layout first");
  else dispatch::enter_design(world, mode);
}

}  // namespace

void apply_presentation_keys(ecs::World& world) {
  PresentationMode& mode = dispatch::presentation_mode(world);
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr) return;
  for (const input::InputEvent& e : frame->events) {
    if (e.kind != input::EventKind::key_down) continue;
    if (designing(world)) {
      apply_design_key(world, mode, e);
      continue;
    }
    const input::EditKey edit = input::edit_key(e);
    const bool ctrl = (e.mods & input::key_mod::ctrl) != 0;
    if (edit == input::EditKey::undo && mode.undone < mode.history.size()) {
      undo(world, mode);
    } else if (edit == input::EditKey::redo && mode.undone > 0) {
      redo(world, mode);
    } else if (edit == input::EditKey::cancel) {
      dispatch::select(world, std::nullopt, 0);
      mode.state = PresentationState::viewing;
      dispatch::give_feedback(world, mode, "nothing selected");
    } else if (!ctrl && e.key == 'B') {
      start_design(world, mode);
    } else if (!ctrl && e.key == 'L') {
      toggle_layout(world, mode);
    } else if (!ctrl && e.key == 'I' && dispatch::selected_building(world)) {
      mode.state = mode.state == PresentationState::inflation ? PresentationState::sketch : PresentationState::inflation;
      dispatch::give_feedback(world, mode, mode.state == PresentationState::inflation ? "inflation mode: stroke across the outline" : "sketch mode");
    }
  }
}

}  // namespace sks::systems
