#include "systems/presentation/occlusion.hpp"

#include <algorithm>
#include <stdexcept>

#include "components/building.hpp"

namespace sks::presentation {

namespace {

double weighted(const OcclusionMeasure& measure, double above) {
  double sum = 0.0, weight = 0.0;
  for (const BuildingOcclusion& b : measure.buildings)
    if (b.covered > 0 && b.importance > above) {
      sum += b.importance * b.hidden;
      weight += b.importance;
    }
  return weight > 0.0 ? sum / weight : 0.0;
}

}  // namespace

double OcclusionMeasure::mean_importance() const {
  if (buildings.empty()) return 0.0;
  double sum = 0.0;
  for (const BuildingOcclusion& b : buildings) sum += b.importance;
  return sum / static_cast<double>(buildings.size());
}

OcclusionMeasure measure_occlusion(const ecs::World& world, const IdBuffer& ids) {
  OcclusionMeasure m;
  const std::size_t n = ids.buildings().size();
  m.pairwise.assign(n * n, 0.0);
  const double scale = ids.width() > 0 ? canvas_width / ids.width() : 1.0;
  const std::size_t width = static_cast<std::size_t>(ids.width());
  std::vector<std::uint64_t> counts(n);
  for (std::uint32_t j = 0; j < n; ++j) {
    const BuildingRaster& r = ids.buildings()[j];
    BuildingOcclusion b{r.entity, static_cast<double>(world.read<Building>(r.entity).importance), r.covered, r.visible, 0.0, {}};
    const std::span<const std::uint32_t> pixels = ids.coverage(j);
    if (r.covered > 0 && pixels.size() != r.covered) throw std::logic_error("measure_occlusion: the id buffer was made without its coverage");
    std::fill(counts.begin(), counts.end(), std::uint64_t{0});
    double sx = 0.0, sy = 0.0;
    for (const std::uint32_t p : pixels) {
      // Only the nearest is known per pixel: who else is behind it there does not matter here.
      const std::uint32_t nearest = ids.at_index(p);
      if (nearest != j && nearest != no_building) ++counts[nearest];
      sx += static_cast<double>(p % width) + 0.5;
      sy += static_cast<double>(p / width) + 0.5;
    }
    if (r.covered > 0) {
      const double covered = static_cast<double>(r.covered);
      b.hidden = 1.0 - static_cast<double>(r.visible) / covered;
      b.centroid = glm::dvec2(sx / covered, sy / covered) * scale;
      for (std::size_t i = 0; i < n; ++i) m.pairwise[i * n + j] = static_cast<double>(counts[i]) / covered;
    }
    m.buildings.push_back(b);
  }
  return m;
}

OcclusionMeasure measure_occlusion(const ecs::World& world, int scale) { return measure_occlusion(world, IdBuffer(world, scale, true)); }

double weighted_hidden(const OcclusionMeasure& measure) { return weighted(measure, -1.0); }

double important_weighted_hidden(const OcclusionMeasure& measure) { return weighted(measure, measure.mean_importance()); }

}  // namespace sks::presentation
