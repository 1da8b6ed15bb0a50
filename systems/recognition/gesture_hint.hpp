#pragma once
// Hints while drawing (the seed thesis' intelli-sense): the likely gesture of a stroke that is not
// finished yet. Each template is also kept cut at fractions of its path length (20% to 100%);
// the partial stroke is matched against all of them, so the best match also says how much of the
// gesture has been drawn. A hint is offered from an estimated 40% of the gesture on.

#include <array>
#include <cstddef>
#include <vector>

#include "systems/recognition/template_recognizer.hpp"

namespace sks::recognition {

inline constexpr std::array<double, 9> hint_fractions = {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
inline constexpr double hint_from_fraction = 0.4;

// prefixes[c][e][f]: example e of class c cut at hint_fractions[f].
struct PrefixModel {
  std::vector<std::vector<std::array<StrokeShape, hint_fractions.size()>>> prefixes;
  std::vector<bool> rotation_invariant;  // per class, as the template recognizer decided
};

struct GestureHint {
  std::size_t best = 0;
  double drawn = 0.0;       // the estimated share of the gesture drawn so far
  double confidence = 0.0;  // 1 - (best distance / second class's), 0 to 1
  bool available = false;   // drawn >= 40% and at least two classes
};

// The first `fraction` of a stroke's path length, the cut point interpolated.
StrokePoints stroke_prefix(const StrokePoints& points, double fraction);

PrefixModel train_prefixes(const std::vector<std::vector<StrokePoints>>& examples, const TemplateModel& templates);
GestureHint hint_for_partial_stroke(const PrefixModel& model, const StrokePoints& partial);

}  // namespace sks::recognition
