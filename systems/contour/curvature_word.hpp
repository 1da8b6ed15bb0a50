#pragma once
// Curvature extrema along a contour loop and their word in Leyton's codon alphabet:
// M+ (a convex maximum: a protrusion's tip), m- (a concave minimum: an indentation),
// m+ (a convex minimum: a flattening), M- (a concave maximum). Extrema alternate strictly: they
// are found with hysteresis from the global maximum, so noise cannot make "M+ M+" pairs.

#include <cstddef>
#include <string>
#include <vector>

#include "components/contour.hpp"

namespace sks::contour {

// Signed Menger curvature at each sample (positive where the loop turns towards its inside),
// smoothed by repeated [1 2 1]/4 passes (18 passes: a Gaussian of about 3 samples).
std::vector<double> smoothed_curvature(const ContourLoop& loop, int passes = 18);

struct CurvatureExtremum {
  std::size_t index = 0;
  double curvature = 0.0;
  bool maximum = false;
};

// `threshold`: how far curvature must swing back to confirm an extremum, in 1/pixels.
std::vector<CurvatureExtremum> curvature_extrema(const std::vector<double>& curvature, double threshold);

// "M+ m+ M+ m+" for an ellipse; empty for a loop with fewer than three samples.
std::string curvature_word(const ContourLoop& loop, double threshold);

// The threshold that keeps the word the same at every zoom: a fraction of the largest curvature
// a shape of this size can show.
inline double codon_threshold(double max_weight) { return 0.2 / max_weight; }

}  // namespace sks::contour
