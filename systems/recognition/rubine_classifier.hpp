#pragma once
// Rubine's linear classifier: per-class mean feature vectors, one covariance pooled over the
// classes, linear evaluators v_c = w_c . f + w_c0, the estimated probability of correct
// classification P~ = 1 / sum_j exp(v_j - v_best), and the Mahalanobis outlier test.
//
// Two changes make it work with few examples (research notes, section 3):
// - The pooled covariance has sum(E_c) - C degrees of freedom: none at one example per class,
//   too few for 13 features at two. It is shrunk towards its own diagonal with F + 2 pseudo
//   degrees of freedom (at one example per class, towards the diagonal of the scatter of all
//   examples), so it is always invertible and never trusts correlations it cannot have measured.
// - The inverse of an estimated covariance overstates the true precision by dof / (dof - F - 1);
//   the evaluators use the corrected precision, so that P~ and d^2 mean what they say at small k.

#include <cstddef>
#include <vector>

#include "systems/recognition/rubine_features.hpp"
#include "systems/recognition/symmetric_matrix.hpp"

namespace sks::recognition {

inline constexpr double rubine_acceptance_probability = 0.80;  // the seed thesis' threshold

struct RubineModel {
  std::vector<FeatureVector> means;     // per class
  std::vector<std::size_t> counts;      // training examples per class
  SquareMatrix precision{rubine_feature_count};  // corrected inverse of the regularised covariance
  std::vector<FeatureVector> weights;   // w_c = precision * mean_c
  std::vector<double> biases;           // w_c0 = -1/2 w_c . mean_c
  double degrees_of_freedom = 0.0;      // of the pooled estimate, pseudo degrees included
};

struct RubineResult {
  std::size_t best = 0;
  double probability = 0.0;   // P~
  double mahalanobis = 0.0;   // d^2 to the best class's mean, with the small-sample correction
  bool outlier = false;
  bool accepted = false;      // P~ >= 0.80 and not an outlier
  std::vector<double> scores; // v_c per class
};

// What training needs from the examples; kept apart so that leave-one-out can remove one example
// without going over all of them again.
struct RubineStatistics {
  std::vector<FeatureVector> means;
  std::vector<std::size_t> counts;
  SquareMatrix scatter{rubine_feature_count};  // pooled within-class scatter
  FeatureVector total_scatter{};               // per feature, about the mean of all examples
  std::size_t total = 0;
};

RubineStatistics rubine_statistics(const std::vector<std::vector<FeatureVector>>& examples);
// The statistics without example `f` of class `c` (which must keep at least one example); the
// total scatter, used only when no class has two examples, is left as it is.
RubineStatistics without_example(const RubineStatistics& statistics, std::size_t c, const FeatureVector& f);
RubineModel rubine_model(const RubineStatistics& statistics);

// examples[c] holds class c's feature vectors; every class needs at least one.
// Throws std::logic_error for an empty class or no classes.
RubineModel train_rubine(const std::vector<std::vector<FeatureVector>>& examples);

// The evaluators (weights, biases) from the means and the precision; used by training and loading.
void compute_evaluators(RubineModel& model);

RubineResult classify_rubine(const RubineModel& model, const FeatureVector& features);

// Rubine's two time features, f12 (maximum speed) and f13 (duration), are the last two.
inline constexpr std::size_t first_time_feature = rubine_feature_count - 2;

// The same classes over the geometric features f1..f11 alone: the marginal of each class's
// Gaussian, whose precision is the Schur complement of the time block, P_gg - P_gt P_tt^-1 P_tg.
// The time features get no weight in it, so a stroke whose timing cannot be believed is
// classified by its shape as the full model would classify it with its time features unknown.
RubineModel without_time_features(const RubineModel& model);

// The outlier limit on d^2 for a class trained on `count` examples: Rubine's F^2 / 2, widened by
// the uncertainty of a mean estimated from `count` examples (factor 1 + 1 / count).
double rubine_outlier_limit(std::size_t count);

}  // namespace sks::recognition
