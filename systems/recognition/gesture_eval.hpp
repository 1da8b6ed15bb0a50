#pragma once
// The user-dependent evaluation protocol of the $1 study: for each subject and speed separately,
// train on k random strokes per class and test on the rest, over seeded random splits (sks::Prng,
// the same splits for every recognizer). With `unseen`, each class in turn is also left out of
// training and all its strokes are shown: the share rejected measures how well non-gestures are
// filtered.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "systems/recognition/gesture_hint.hpp"
#include "systems/recognition/gesture_recognizer.hpp"
#include "systems/recognition/labelled_strokes.hpp"

namespace sks::recognition {

struct EvalOptions {
  std::size_t k = 1;
  std::size_t splits = 10;
  std::uint64_t seed = 1;
  RecognizerKind kind = RecognizerKind::combined;
  bool reject = false;   // rejected strokes count as errors (otherwise nothing is rejected)
  bool unseen = false;   // also run the left-out-class test
  double partial = 0.0;  // > 0: test strokes cut to this share of their path, recognized by the drawing hint
};

struct Confusion {
  std::string truth;
  std::string chosen;
  std::size_t count = 0;
};

struct EvalResult {
  std::size_t trials = 0;
  std::size_t correct = 0;     // accepted (when rejecting) and right
  std::size_t rejected = 0;
  std::size_t unseen_trials = 0;
  std::size_t unseen_rejected = 0;
  std::vector<Confusion> confusions;  // most frequent first, ties by names

  double accuracy() const { return trials ? static_cast<double>(correct) / static_cast<double>(trials) : 0.0; }
  double rejection_rate() const { return trials ? static_cast<double>(rejected) / static_cast<double>(trials) : 0.0; }
  double unseen_rejection_rate() const {
    return unseen_trials ? static_cast<double>(unseen_rejected) / static_cast<double>(unseen_trials) : 0.0;
  }
};

// Throws GestureFileError when a subject's class has k strokes or fewer (nothing left to test).
EvalResult evaluate(const std::vector<LabelledStroke>& strokes, const EvalOptions& options);

const char* recognizer_name(RecognizerKind kind);

}  // namespace sks::recognition
