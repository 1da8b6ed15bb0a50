#include "systems/contour/contour_system.hpp"

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "systems/contour/contour_tracking.hpp"
#include "systems/contour/dirty_region.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::systems {

void update_contour(ecs::World& world) {
  const Skeleton* skeleton = world.read_singleton<Skeleton>();
  if (skeleton == nullptr) return;
  const Contour* current = world.read_singleton<Contour>();
  if (current != nullptr && current->skeleton_revision == skeleton->revision) return;
  const contour::SkeletonField field(*skeleton);
  // While a structuring stroke goes on, the contour follows from the last tick's, with its
  // topology checked where the skeleton changed; otherwise it is extracted afresh.
  const StructuringGesture* gesture = world.read_singleton<StructuringGesture>();
  const bool tracking = gesture != nullptr && gesture->active && current != nullptr && !current->loops.empty();
  std::vector<ContourSourceEdge> edges = contour::source_edges(*skeleton);
  Contour& contour = world.singleton<Contour>();
  if (tracking) {
    contour::follow_skeleton_change(field, contour.source_edges, edges, contour);
  } else {
    contour.loops = contour::extract_contour(field, contour.spacing);
  }
  contour.skeleton_revision = skeleton->revision;
  contour.source_edges = std::move(edges);
}

}  // namespace sks::systems
