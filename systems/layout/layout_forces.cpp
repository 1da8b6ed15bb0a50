#include "systems/layout/layout_forces.hpp"

#include <algorithm>
#include <stdexcept>

#include "systems/layout/layout_parameters.hpp"

namespace sks::layout {

std::vector<BodyForce> occlusion_forces(std::span<const LayoutBody> bodies, std::span<const double> occlusion,
                                        std::span<const glm::dvec2> centroids, const glm::dvec2& ground_right,
                                        std::span<std::int8_t> sides) {
  const std::size_t n = bodies.size();
  if (occlusion.size() != n * n || centroids.size() != n || sides.size() != n * n) throw std::logic_error("occlusion_forces: sizes do not match the bodies");
  std::vector<BodyForce> forces(n);
  if (n == 0) return forces;
  double mean = 0.0;
  for (const LayoutBody& b : bodies) mean += b.importance;
  mean /= static_cast<double>(n);
  if (!(mean > 0.0)) return forces;
  for (std::size_t i = 0; i < n; ++i) {
    double sideways = 0.0, caused = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || !(bodies[j].importance > bodies[i].importance)) continue;
      const double weighted = bodies[j].importance / mean * occlusion[i * n + j];
      if (weighted == 0.0) continue;
      std::int8_t& side = sides[i * n + j];
      // Exactly in line, to the right.
      if (side == 0) side = centroids[i].x >= centroids[j].x ? std::int8_t{1} : std::int8_t{-1};
      sideways += weighted * side;
      caused += weighted;
    }
    forces[i].lean = ground_right * (bend_gain * sideways);
    const double relative = (bodies[i].importance - mean) / mean;
    forces[i].stretch = relative > 0.0 ? grow_gain * relative : shrink_gain * relative * std::min(1.0, caused / shrink_full_occlusion);
  }
  return forces;
}

}  // namespace sks::layout
