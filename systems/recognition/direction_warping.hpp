#pragma once
// Elastic matching of two strokes' step directions: dynamic time warping, as Jackknife (Taranta
// et al., CHI 2017) matches gestures. A fixed resampling puts a corner or a cusp at a step that
// depends on how long each part of the stroke took to draw; warping lets it shift by up to
// warping_band steps and still meet its counterpart, which the point to point distances of the
// template recognizer cannot.
//
// The cost of matching two steps is 1 - cos of the angle between them; the distance is the least
// total cost of a monotone warping path divided by the number of steps, 0 to 2.

#include <cstddef>

#include "systems/recognition/stroke_template.hpp"

namespace sks::recognition {

inline constexpr std::size_t warping_band = 2;  // Sakoe-Chiba window, in steps either side

// cos and sin of an angle.
struct Rotation {
  double cos = 1.0;
  double sin = 0.0;
};

// `rotation`: the angle by which `stored` is turned before matching (for classes drawn in any
// orientation). Gives up and returns a value above `give_up_above` as soon as every warping path
// is sure to cost more than it.
double direction_warping(const StepVector& stored, const StepVector& candidate, Rotation rotation, double give_up_above);

// The rotation that best aligns the stored positions of a fit with the candidate's (none for a
// degenerate fit).
Rotation best_rotation(const RotationFit& positions);

}  // namespace sks::recognition
