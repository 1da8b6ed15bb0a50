#include "systems/contour/contour_reading_system.hpp"

#include <algorithm>
#include <utility>

#include "components/contour.hpp"
#include "components/contour_reading.hpp"
#include "components/skeleton.hpp"
#include "systems/contour/curvature_word.hpp"

namespace sks::systems {

namespace {

LoopReading read_loop(const ContourLoop& loop, double threshold) {
  LoopReading reading;
  if (loop.points.size() < 3) return reading;
  for (const contour::CurvatureExtremum& e : contour::curvature_extrema(contour::smoothed_curvature(loop), threshold))
    reading.codons.push_back({static_cast<std::uint32_t>(e.index), e.curvature, e.maximum});
  return reading;
}

}  // namespace

void read_contour_curvature(ecs::World& world) {
  const Contour* contour = world.read_singleton<Contour>();
  const Skeleton* skeleton = world.read_singleton<Skeleton>();
  if (contour == nullptr || skeleton == nullptr) return;
  const ContourReading* current = world.read_singleton<ContourReading>();
  if (current != nullptr && current->skeleton_revision == contour->skeleton_revision) return;
  float largest_weight = 0.0f;
  for (const SkeletonNode& n : skeleton->nodes) largest_weight = std::max(largest_weight, n.weight);
  const double threshold = contour::codon_threshold(largest_weight);
  ContourReading reading;
  reading.skeleton_revision = contour->skeleton_revision;
  for (const ContourLoop& loop : contour->loops) reading.loops.push_back(read_loop(loop, threshold));
  world.singleton<ContourReading>() = std::move(reading);
}

}  // namespace sks::systems
