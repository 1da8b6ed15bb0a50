#include "systems/contour/structuring_system.hpp"

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/quantize.hpp"
#include "systems/contour/branch_joining.hpp"
#include "systems/contour/stroke_operator.hpp"
#include "systems/contour/structuring.hpp"
#include "systems/contour/skeleton_history_ops.hpp"

namespace sks::systems {

namespace {

using input::EventKind;
using input::InputEvent;

enum class Phase { press, drag, release, none };

Phase phase_of(const InputEvent& e) {
  const bool left = e.button == static_cast<std::uint8_t>(input::MouseButton::left);
  if ((e.kind == EventKind::pen_down && (e.pen_flags & input::pen_flag::eraser) == 0) ||
      (e.kind == EventKind::mouse_down && left))
    return Phase::press;
  if (e.kind == EventKind::pen_move || e.kind == EventKind::mouse_move) return Phase::drag;
  if (e.kind == EventKind::pen_up || e.kind == EventKind::pen_leave || (e.kind == EventKind::mouse_up && left))
    return Phase::release;
  return Phase::none;
}

glm::vec2 position_of(const InputEvent& e) { return {input::position_pixels(e.x), input::position_pixels(e.y)}; }

void begin(StructuringGesture& gesture, const Skeleton& skeleton, glm::vec2 at) {
  const contour::SkeletonField field(skeleton);
  if (contour::choose_operator(field, at).op != StrokeOperator::structuring) return;
  BranchGesture branch = contour::begin_branch(field, at);
  gesture.active = true;
  gesture.base = skeleton;
  gesture.branch = std::move(branch);
}

// During a stroke the skeleton is the base plus the branch after it: cutting the branch off
// gives the base back without copying it. The revision is left to the caller to move on.
void restore_base(Skeleton& skeleton, const Skeleton& base) {
  skeleton.nodes.resize(base.nodes.size());
  skeleton.edges.resize(base.edges.size());
}

void follow(StructuringGesture& gesture, glm::vec2 tool) {
  if (contour::follow_tool(gesture.branch, tool)) gesture.branch.direction = contour::next_direction(gesture.base, gesture.branch);
}

}  // namespace

void apply_structuring(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || frame->events.empty() || world.read_singleton<Skeleton>() == nullptr) return;
  StructuringGesture& gesture = world.singleton<StructuringGesture>();
  Skeleton& skeleton = world.singleton<Skeleton>();
  bool changed = false;
  for (const InputEvent& e : frame->events) {
    const Phase phase = phase_of(e);
    if (phase == Phase::press && !gesture.active) {
      begin(gesture, skeleton, position_of(e));
    } else if (phase == Phase::drag && gesture.active) {
      follow(gesture, position_of(e));
      changed = true;
    } else if (phase == Phase::release && gesture.active) {
      if (e.kind != EventKind::pen_leave) follow(gesture, position_of(e));
      record_studio_operation(world, gesture.base);
      restore_base(skeleton, gesture.base);
      const Contour* live = world.read_singleton<Contour>();
      contour::join_branch(skeleton, gesture.branch, live != nullptr ? std::span<const ContourLoop>(live->loops) : std::span<const ContourLoop>());
      gesture.active = false;
      changed = false;
    }
  }
  if (changed) {
    // The live shape: the skeleton as it was, plus the branch so far.
    restore_base(skeleton, gesture.base);
    contour::append_branch(gesture.branch, skeleton, 0);
    ++skeleton.revision;
  }
}

}  // namespace sks::systems
