#include "systems/posture/ghost_contour_system.hpp"

#include "components/contour.hpp"
#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"
#include "systems/posture/ghost_tracking.hpp"

namespace sks::systems {

void update_ghost_contour(ecs::World& world) {
  const PosturingGesture* gesture = world.read_singleton<PosturingGesture>();
  const GhostContour* current = world.read_singleton<GhostContour>();
  if (gesture == nullptr || !gesture->active) {
    if (current != nullptr && !current->contour.loops.empty()) {
      GhostContour& ghost = world.singleton<GhostContour>();
      ghost.contour.loops.clear();
      ghost.posture.clear();
    }
    return;
  }
  if (current != nullptr && !current->contour.loops.empty() && current->contour.skeleton_revision == gesture->posed.revision)
    return;
  const Skeleton* document = world.read_singleton<Skeleton>();
  const Contour* shape = world.read_singleton<Contour>();
  if (document == nullptr || shape == nullptr) return;
  GhostContour& ghost = world.singleton<GhostContour>();
  if (ghost.contour.loops.empty()) {
    // The drag starts from the shape as it is, in the branch's posture before the drag.
    ghost.contour = *shape;
    ghost.posture.clear();
    for (const std::uint32_t n : gesture->branch) ghost.posture.push_back(document->nodes[n].position);
  }
  posture::follow_posture({*document, gesture->branch, gesture->details, ghost.posture, gesture->posture}, ghost.contour);
  ghost.posture = gesture->posture;
  ghost.contour.skeleton_revision = gesture->posed.revision;
}

}  // namespace sks::systems
