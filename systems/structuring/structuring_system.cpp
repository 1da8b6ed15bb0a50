#include "systems/structuring/structuring_system.hpp"

#include "components/contour.hpp"
#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/pen_phase.hpp"
#include "systems/structuring/branch_joining.hpp"
#include "systems/structuring/carving.hpp"
#include "systems/structuring/stroke_operator.hpp"
#include "systems/structuring/structuring.hpp"
#include "systems/history/skeleton_history_ops.hpp"

namespace sks::systems {

namespace {

using input::PenPhase;
using input::EventKind;
using input::InputEvent;

// Structuring from inside, carving from outside; a stroke from the contour is posturing's.
void begin(StructuringGesture& gesture, const Skeleton& skeleton, const Contour* shape, glm::vec2 at) {
  const contour::SkeletonField field(skeleton);
  const StrokeOperator op = contour::choose_operator(field, shape, at).op;
  if (op == StrokeOperator::structuring) {
    gesture.branch = contour::begin_branch(field, at);
  } else if (op == StrokeOperator::removal && shape != nullptr && !shape->loops.empty()) {
    gesture.branch = contour::begin_carving(field, *shape, at);
  } else {
    return;
  }
  gesture.active = true;
  gesture.carving = op == StrokeOperator::removal;
  gesture.base = skeleton;
}

void finish(StructuringGesture& gesture, Skeleton& skeleton, const Contour* live) {
  if (gesture.carving) {
    contour::append_branch(gesture.branch, skeleton, 0, true);
    ++skeleton.revision;
  } else {
    contour::join_branch(skeleton, gesture.branch, live != nullptr ? std::span<const ContourLoop>(live->loops) : std::span<const ContourLoop>());
  }
  gesture.active = false;
  gesture.carving = false;
}

// During a stroke the skeleton is the base plus the branch after it: cutting the branch off
// gives the base back without copying it. The revision is left to the caller to move on.
void restore_base(Skeleton& skeleton, const Skeleton& base) {
  skeleton.nodes.resize(base.nodes.size());
  skeleton.edges.resize(base.edges.size());
}

void follow(StructuringGesture& gesture, glm::vec2 tool) {
  if (!contour::follow_tool(gesture.branch, tool)) return;
  gesture.branch.direction =
      gesture.carving ? contour::carving_direction(gesture.branch) : contour::next_direction(gesture.base, gesture.branch);
}

}  // namespace

void apply_structuring(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || frame->events.empty() || world.read_singleton<Skeleton>() == nullptr) return;
  StructuringGesture& gesture = world.singleton<StructuringGesture>();
  Skeleton& skeleton = world.singleton<Skeleton>();
  // One operation at a time: a press during a posturing drag (a second button) starts nothing.
  const PosturingGesture* posturing = world.read_singleton<PosturingGesture>();
  const bool posturing_active = posturing != nullptr && posturing->active;
  bool changed = false;
  for (const InputEvent& e : frame->events) {
    const PenPhase phase = input::tip_phase(e);
    if (phase == PenPhase::press && !gesture.active && !posturing_active) {
      begin(gesture, skeleton, world.read_singleton<Contour>(), input::pen_position(e));
    } else if (phase == PenPhase::drag && gesture.active) {
      follow(gesture, input::pen_position(e));
      changed = true;
    } else if (phase == PenPhase::release && gesture.active) {
      if (e.kind != EventKind::pen_leave) follow(gesture, input::pen_position(e));
      record_studio_operation(world, gesture.base);
      restore_base(skeleton, gesture.base);
      finish(gesture, skeleton, world.read_singleton<Contour>());
      changed = false;
    }
  }
  if (changed) {
    // The live shape: the skeleton as it was, plus the branch so far.
    restore_base(skeleton, gesture.base);
    contour::append_branch(gesture.branch, skeleton, 0, gesture.carving);
    ++skeleton.revision;
  }
}

}  // namespace sks::systems
