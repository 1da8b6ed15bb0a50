#pragma once
// Rubine's 13 stroke features (Specifying gestures by example, SIGGRAPH 1991), computed after his
// 3-pixel point filter. Angles in radians from portable_atan2, so the features are the same bits
// on every platform.

#include <array>
#include <cstddef>

#include "systems/recognition/stroke_points.hpp"

namespace sks::recognition {

inline constexpr std::size_t rubine_feature_count = 13;
using FeatureVector = std::array<double, rubine_feature_count>;

// f1, f2: cosine and sine of the initial direction (first to third point); f3, f4: length and
// angle of the bounding box diagonal; f5: first-to-last distance; f6, f7: its cosine and sine;
// f8: total length; f9, f10, f11: total, absolute and squared turning angle; f12: maximum squared
// speed (px^2/ms^2); f13: duration (ms). `points` is taken as it is (filter it first).
FeatureVector rubine_features(const StrokePoints& points);

// The features of a raw stroke: Rubine's filter, then the features.
FeatureVector stroke_features(const StrokePoints& raw_points);

}  // namespace sks::recognition
