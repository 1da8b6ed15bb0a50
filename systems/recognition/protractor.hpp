#pragma once
// Protractor as published (Li, CHI 2010), orientation-invariant: 16 resampled points, centred and
// scaled to a unit vector, nearest template by the best cosine over all rotations. Kept as the
// baseline the other recognizers are measured against on the same splits.

#include <array>
#include <cstddef>
#include <vector>

#include "systems/recognition/stroke_points.hpp"

namespace sks::recognition {

inline constexpr std::size_t protractor_points = 16;
using ProtractorVector = std::array<double, 2 * protractor_points>;

struct ProtractorModel {
  std::vector<std::vector<ProtractorVector>> classes;
};

ProtractorVector make_protractor_vector(const StrokePoints& points);
ProtractorModel train_protractor(const std::vector<std::vector<StrokePoints>>& examples);

// The class of the most similar template, and that similarity (cosine, -1 to 1).
struct ProtractorResult {
  std::size_t best = 0;
  double similarity = -1.0;
};
ProtractorResult classify_protractor(const ProtractorModel& model, const StrokePoints& points);

}  // namespace sks::recognition
