#include "systems/posture/posturing_system.hpp"

#include <vector>

#include "components/contour.hpp"
#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "engine/input/edit_keys.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/pen_phase.hpp"
#include "systems/posture/beam_chain.hpp"
#include "systems/posture/characteristic_branch.hpp"
#include "systems/posture/rigid_details.hpp"
#include "systems/history/skeleton_history_ops.hpp"
#include "systems/structuring/stroke_operator.hpp"

namespace sks::systems {

namespace {

using input::PenPhase;

void grab(PosturingGesture& g, const Skeleton& skeleton, const Contour* shape, glm::vec2 at) {
  const contour::OperatorChoice choice = contour::choose_operator(contour::SkeletonField(skeleton), shape, at);
  if (choice.op != StrokeOperator::posturing) return;
  const posture::CharacteristicBranch branch = posture::characteristic_branch(skeleton, choice.snapped);
  if (branch.nodes.size() < 2) return;
  g.active = true;
  g.branch = branch.nodes;
  g.rank = branch.rank;
  g.posture.clear();
  for (const std::uint32_t n : g.branch) g.posture.push_back(skeleton.nodes[n].position);
  g.tool = at;
  g.details = posture::find_details(skeleton, g.branch);
  g.posed = skeleton;
}

void drag(PosturingGesture& g, const Skeleton& skeleton, glm::vec2 at) {
  std::vector<float> widths;
  widths.reserve(g.branch.size());
  for (const std::uint32_t n : g.branch) widths.push_back(skeleton.nodes[n].weight);
  g.posture = posture::bend_chain(g.posture, widths, at - g.tool);
  g.tool = at;
  const std::uint32_t revision = g.posed.revision;
  g.posed = posture::pose_skeleton(skeleton, g.branch, g.posture, g.details);
  g.posed.revision = revision + 1;
}

void end(PosturingGesture& g) {
  g.active = false;
  g.branch.clear();
  g.posture.clear();
  g.details.clear();
  g.posed = {};
}

}  // namespace

void apply_posturing(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || frame->events.empty() || world.read_singleton<Skeleton>() == nullptr) return;
  const StructuringGesture* structuring = world.read_singleton<StructuringGesture>();
  if (structuring != nullptr && structuring->active) return;
  PosturingGesture& gesture = world.singleton<PosturingGesture>();
  for (const input::InputEvent& e : frame->events) {
    const PenPhase phase = input::tip_phase(e);
    const Skeleton& skeleton = *world.read_singleton<Skeleton>();
    if (!gesture.active) {
      if (phase == PenPhase::press) grab(gesture, skeleton, world.read_singleton<Contour>(), input::pen_position(e));
    } else if (input::edit_key(e) == input::EditKey::cancel) {
      end(gesture);
    } else if (phase == PenPhase::drag) {
      drag(gesture, skeleton, input::pen_position(e));
    } else if (phase == PenPhase::release) {
      if (e.kind != input::EventKind::pen_leave) drag(gesture, skeleton, input::pen_position(e));
      record_studio_operation(world, skeleton);
      Skeleton& document = world.singleton<Skeleton>();
      const std::uint32_t revision = document.revision;
      document = gesture.posed;
      document.revision = revision + 1;
      end(gesture);
    }
  }
}

}  // namespace sks::systems
