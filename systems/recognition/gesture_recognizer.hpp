#pragma once
// The trained recognizer of a gesture set: Rubine's classifier and the template recognizer over
// the same classes, and their combined decision.
//
// The combined decision chooses between the template matcher's two nearest classes (where the
// shapes are clearly apart, Rubine, which errs more, may not overrule them) by adding the two
// recognizers' squared distances, each in its own unit: the template distance over the mean
// leave-one-out distance within classes, and Rubine's d^2 over the number of features (its
// expected value for a member of the class), times a fusion weight. The weight is set per user
// from leave-one-out errors on the training examples (gesture_recognizer.cpp); with one example
// per class there is nothing to leave out, and Rubine's covariance is a guess: 0.
// A stroke is accepted when it lies within the template matcher's rejection limit of a template
// of the chosen class.
// Rubine's time features count only where both sides' times are a pen's: the training examples'
// (a generated set's are not) and the candidate's (stroke_timing.hpp); otherwise Rubine's model
// over the geometric features alone is used, so that the class and the acceptance of a stroke do
// not depend on the rate or the bursts its samples came in. (Requiring Rubine's P~ and outlier test as well, or agreement of the two,
// rejected more valid strokes than it added unseen ones on the development data.)

#include <cstddef>
#include <string>
#include <vector>

#include "systems/recognition/protractor.hpp"
#include "systems/recognition/rubine_classifier.hpp"
#include "systems/recognition/template_recognizer.hpp"

namespace sks::recognition {

// Examples per class the combined decision warps: the nearest few in position (gesture_recognizer.cpp).
inline constexpr std::size_t warping_candidates = 3;

// protractor: the published baseline (no rejection), for comparison on the same splits.
enum class RecognizerKind { rubine, templates, combined, protractor };

struct GestureRecognizer {
  std::vector<std::string> class_names;
  RubineModel rubine;
  RubineModel rubine_without_time;  // derived from `rubine` (without_time_features)
  bool examples_timed = true;       // the examples' times are a pen's, not a generator's
  TemplateModel templates;
  ProtractorModel protractor;
  double fusion_weight = 0.0;
};

struct Recognition {
  std::size_t best = 0;
  double score = 0.0;   // rubine: P~; protractor: cosine; template: distance to the nearest template; combined: fused distance
  bool accepted = false;
};

// examples[c] are the strokes of class_names[c] (raw points; the recognizers preprocess them);
// `examples_timed` false: their times were made up, and Rubine's time features are never used.
GestureRecognizer train_recognizer(const std::vector<std::string>& class_names,
                                   const std::vector<std::vector<StrokePoints>>& examples, bool examples_timed = true);

// The Rubine model that applies to a stroke with these points: with its time features where the
// examples' and the stroke's times can both be believed, else without them.
const RubineModel& rubine_for(const GestureRecognizer& recognizer, const StrokePoints& points);

Recognition recognize(const GestureRecognizer& recognizer, const StrokePoints& points, RecognizerKind kind);

}  // namespace sks::recognition
