#pragma once
// Protractor's stroke vectors (Li, CHI 2010): a stroke resampled to N points equally spaced along
// its path, moved so that its centroid is the origin and scaled to unit length as one 2N vector,
// and the closed-form best rotation between two such vectors. Only sqrt is used.

#include <array>
#include <cmath>
#include <cstddef>

#include "systems/recognition/stroke_points.hpp"

namespace sks::recognition {

inline constexpr std::size_t template_points = 32;
using TemplateVector = std::array<double, 2 * template_points>;  // x0, y0, x1, y1, ...

// The unit directions from each resampled point to the next, scaled to unit length as a whole
// (as Penny Pincher and Jackknife use them): they see corners and curvature that point positions
// blur, such as a square bracket against a curly brace.
using DirectionVector = std::array<double, 2 * (template_points - 1)>;

// The unit directions of the same steps, each on its own (a zero step stays zero), for elastic
// matching (direction_warping.hpp), which compares steps one by one.
using StepVector = DirectionVector;

struct StrokeShape {
  TemplateVector positions{};
  DirectionVector directions{};
  StepVector steps{};
};

// `n` points equally spaced along the path, the first and last included.
StrokePoints resample(const StrokePoints& points, std::size_t n);

// N resampled points as one 2N vector with their centroid at the origin and unit length (zero
// when all points coincide or there are not N of them).
template <std::size_t N>
std::array<double, 2 * N> centred_unit_vector(const StrokePoints& r) {
  std::array<double, 2 * N> v{};
  if (r.size() != N) return v;
  double cx = 0.0, cy = 0.0;
  for (const StrokePoint& p : r) {
    cx += p.x;
    cy += p.y;
  }
  cx /= static_cast<double>(N);
  cy /= static_cast<double>(N);
  double norm = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    v[2 * i] = r[i].x - cx;
    v[2 * i + 1] = r[i].y - cy;
    norm += v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1];
  }
  norm = std::sqrt(norm);
  if (norm > 0.0)
    for (double& x : v) x /= norm;
  return v;
}

TemplateVector make_template_vector(const StrokePoints& points);
StrokeShape make_stroke_shape(const StrokePoints& points);
// The steps of a stroke resampled to template_points points.
// The steps of a stroke resampled to template_points points.
StepVector make_step_vector(const StrokePoints& points);
// The shape of a stroke already resampled to template_points points.
StrokeShape shape_of_resampled(const StrokePoints& resampled);

// a = sum of dot products, b = sum of cross products of corresponding points: rotating one vector
// against the other by t gives the similarity a cos t + b sin t, at best sqrt(a^2 + b^2).
struct RotationFit {
  double a = 0.0;
  double b = 0.0;
};

// Four partial sums in a fixed order: the same bits everywhere, and four independent chains of
// additions instead of one (matching is most of the recognizer's time).
template <std::size_t Size>
RotationFit rotation_fit(const std::array<double, Size>& stored, const std::array<double, Size>& candidate) {
  double a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 8 <= Size; i += 8)
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t j = i + 2 * k;
      a[k] += stored[j] * candidate[j] + stored[j + 1] * candidate[j + 1];
      b[k] += stored[j] * candidate[j + 1] - stored[j + 1] * candidate[j];
    }
  for (std::size_t k = 0; i < Size; i += 2, ++k) {
    a[k] += stored[i] * candidate[i] + stored[i + 1] * candidate[i + 1];
    b[k] += stored[i] * candidate[i + 1] - stored[i + 1] * candidate[i];
  }
  return {(a[0] + a[1]) + (a[2] + a[3]), (b[0] + b[1]) + (b[2] + b[3])};
}

// The best cosine similarity over all rotations, or over rotations within +-45 degrees (the range
// $1 searches), which keeps up apart from down and left apart from right.
double similarity_any_rotation(const RotationFit& fit);
double similarity_within_45_degrees(const RotationFit& fit);

// |t| of the best rotation exceeds 45 degrees.
bool best_rotation_beyond_45_degrees(const RotationFit& fit);

}  // namespace sks::recognition
