#pragma once
// The automatic layout's occlusion forces (seed 001 §6.2; research notes, render.md 1.6), before
// the resistance toward rest that the integrator adds:
//   bend on i:    k_b sum_{j : I_j > I_i} (I_j / mean I) O(i, j) s_ij r
//     r: the camera's right vector in the ground plane; s_ij = +-1: toward the side of the screen
//     where i's centroid lay from j's when i first hid j, so that i's top leans out of j's way.
//     The side is kept from then on: decided afresh each tick it would flip wherever leaning moves
//     the centroids across each other (a building cut by the screen's edge does), and the
//     layout would chatter around the crossing for ever;
//   stretch on i: k_g (I_i - mean I) / mean I above the mean (important buildings grow a little),
//                 k_s (I_i - mean I) / mean I min(1, w_i / w_full) below it, w_i being the
//                 weighted occlusion i causes (an unimportant building shrinks as far as it hides
//                 more important ones; one hiding nothing keeps its height).

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "components/automatic_layout.hpp"

namespace sks::layout {

struct BodyForce {
  glm::dvec2 lean{0.0};
  double stretch = 0.0;
};

// `occlusion`: bodies x bodies, [i * n + j] = O(i, j). `centroids`: each body's on the screen,
// canvas pixels. `ground_right`: unit, world (x, z). `sides`: bodies x bodies, s_ij, 0 while
// undecided; decided here for each pair that starts to count.
std::vector<BodyForce> occlusion_forces(std::span<const LayoutBody> bodies, std::span<const double> occlusion,
                                        std::span<const glm::dvec2> centroids, const glm::dvec2& ground_right,
                                        std::span<std::int8_t> sides);

}  // namespace sks::layout
