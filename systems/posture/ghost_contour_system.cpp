#include "systems/posture/ghost_contour_system.hpp"

#include "components/contour.hpp"
#include "components/posturing_gesture.hpp"
#include "systems/contour/contour_extraction.hpp"

namespace sks::systems {

void update_ghost_contour(ecs::World& world) {
  const PosturingGesture* gesture = world.read_singleton<PosturingGesture>();
  const GhostContour* current = world.read_singleton<GhostContour>();
  if (gesture == nullptr || !gesture->active) {
    if (current != nullptr && !current->contour.loops.empty()) world.singleton<GhostContour>().contour.loops.clear();
    return;
  }
  if (current != nullptr && !current->contour.loops.empty() && current->contour.skeleton_revision == gesture->posed.revision)
    return;
  Contour& ghost = world.singleton<GhostContour>().contour;
  if (ghost.loops.empty()) {
    const Contour* shape = world.read_singleton<Contour>();
    if (shape == nullptr) return;
    ghost = *shape;  // the drag starts from the shape as it is
  }
  contour::track_contour(contour::SkeletonField(gesture->posed), ghost);
  ghost.skeleton_revision = gesture->posed.revision;
}

}  // namespace sks::systems
