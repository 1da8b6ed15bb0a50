#pragma once
// Rubine's input filter: a point closer than `min_distance` pixels to the last kept point is
// dropped, so that jitter of a slow pen does not add length and turning. It matters most on small
// screens (research notes: 0.6 to 5.4 points of accuracy on the $1 logs); the distance should scale
// with the device's pixel density.

#include "systems/recognition/stroke_points.hpp"

namespace sks::recognition {

inline constexpr double rubine_min_distance = 3.0;

StrokePoints filter_close_points(const StrokePoints& points, double min_distance = rubine_min_distance);

}  // namespace sks::recognition
