#include "systems/contour/contour_system.hpp"

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "systems/contour/contour_extraction.hpp"

namespace sks::systems {

void update_contour(ecs::World& world) {
  const Skeleton* skeleton = world.read_singleton<Skeleton>();
  if (skeleton == nullptr) return;
  const Contour* current = world.read_singleton<Contour>();
  if (current != nullptr && current->skeleton_revision == skeleton->revision) return;
  const contour::SkeletonField field(*skeleton);
  Contour& contour = world.singleton<Contour>();
  contour.loops = contour::extract_contour(field, contour.spacing);
  contour.skeleton_revision = skeleton->revision;
}

}  // namespace sks::systems
