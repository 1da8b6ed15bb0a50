#include "systems/studio/tool_system.hpp"

#include "components/contour.hpp"
#include "components/pointer.hpp"
#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "components/tool.hpp"
#include "systems/structuring/carving.hpp"
#include "systems/structuring/stroke_operator.hpp"

namespace sks::systems {

namespace {

Tool tool_at(const ecs::World& world) {
  Tool tool;
  const StructuringGesture* gesture = world.read_singleton<StructuringGesture>();
  if (gesture != nullptr && gesture->active) {
    tool.position = gesture->branch.tip.position;
    tool.radius = gesture->branch.tip.weight;
    tool.would_start = static_cast<std::uint8_t>(gesture->carving ? StrokeOperator::removal : StrokeOperator::structuring);
    tool.drawing = true;
    return tool;
  }
  const PointerState* pointer = world.read_singleton<PointerState>();
  const PosturingGesture* posturing = world.read_singleton<PosturingGesture>();
  if (posturing != nullptr && posturing->active) {
    tool.position = posturing->tool;
    tool.would_start = static_cast<std::uint8_t>(StrokeOperator::posturing);
    tool.drawing = true;
    return tool;
  }
  const Skeleton* skeleton = world.read_singleton<Skeleton>();
  if (pointer == nullptr || skeleton == nullptr || (pointer->from_pen && !pointer->in_range)) return tool;
  const Contour* shape = world.read_singleton<Contour>();
  const contour::SkeletonField field(*skeleton);
  const contour::OperatorChoice choice = contour::choose_operator(field, shape, pointer->position);
  tool.position = choice.snapped;
  tool.radius = choice.op == StrokeOperator::structuring ? choice.distance : 0.0f;
  if (choice.op == StrokeOperator::removal && shape != nullptr && !shape->loops.empty())
    tool.radius = contour::carving_width(field, *shape, pointer->position);
  tool.would_start = static_cast<std::uint8_t>(choice.op);
  return tool;
}

bool same(const Tool& a, const Tool& b) {
  return a.position == b.position && a.radius == b.radius && a.would_start == b.would_start && a.drawing == b.drawing;
}

}  // namespace

void update_tool(ecs::World& world) {
  // No shape, no tool: the presentation has one only while it designs a footprint.
  if (world.read_singleton<Skeleton>() == nullptr) return;
  const Tool next = tool_at(world);
  // Written only when it changes: a pen resting still costs no rehash.
  const Tool* current = world.read_singleton<Tool>();
  if (current == nullptr || !same(*current, next)) world.singleton<Tool>() = next;
}

}  // namespace sks::systems
