#pragma once
// Pseudo-haptic guidance of a structuring stroke (seed 000 §4.2, "Feeling the shape"): the
// branch's tip is the tool position projected radially, from the newest anchor b_k, onto a
// Hügelschäffer egg whose axis is the least-change direction d and whose front passes through
// the tool's distance. Straight ahead the tip is the tool; across d it moves about half as far,
// so the shape resists sideways deformation; straight back it moves half as far, the paper's
// "rear of the egg, where |b_i - b_(i+1)| is divided by 2", for fine corrections. The tip lags
// the pen where the pen strays from d: that lag is the resistance the user feels.
//
// The position is projected, not each motion: a gain applied to every small motion would depend
// on the pen's sample rate (tremor turns each 200 Hz step sideways and the tip falls ever further
// behind) and would drift from the pen for good.
//
// The egg (notes/contour.md §1.7, after Petrović & Malešević): y²(a² + w² + 2wx) = b²(a² - x²),
// narrow end at +x, pointing along d. The ray starts at x = -a/3 so that the front is twice as
// far as the rear, and a = 3/4 makes the front 1. b and w are our choice (the paper gives no
// values): b = 1/2 halves sideways motion, w = 0.15 narrows the front so that a tool slightly off
// d is held closer to the half-line than an ellipse would hold it.

#include <glm/vec2.hpp>

namespace sks::contour {

inline constexpr double egg_half_length = 0.75;    // a
inline constexpr double egg_half_width = 0.5;      // b
inline constexpr double egg_asymmetry = 0.15;      // w
inline constexpr double egg_ray_origin = -0.25;     // -a/3 on the egg's axis

// The egg's distance from the ray's origin along the unit `direction`, given in the egg's frame
// (x along d): 1 straight ahead, 0.5 straight back.
double egg_radius(glm::dvec2 direction);

// The tip for the tool at `tool`, guided by the egg at `anchor` along the unit `d`.
glm::vec2 guided_tip(glm::vec2 anchor, glm::vec2 d, glm::vec2 tool);

}  // namespace sks::contour
