#include "systems/recognition/rubine_classifier.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::recognition {
namespace {

using test::circle;
using test::polyline;

// Four command gestures, `per_class` wobbly examples each.
std::vector<std::vector<FeatureVector>> four_classes(int per_class, std::uint64_t seed = 1) {
  std::vector<std::vector<FeatureVector>> classes(4);
  for (int e = 0; e < per_class; ++e) {
    const std::uint64_t s = seed * 100 + static_cast<std::uint64_t>(e);
    classes[0].push_back(stroke_features(polyline({{0, 100}, {0, 0}}, 10, 2.0, s)));              // up
    classes[1].push_back(stroke_features(polyline({{0, 0}, {0, 100}}, 10, 2.0, s)));              // down
    classes[2].push_back(stroke_features(circle(50, 50, 40, 0.0, true, 40, 2.0, s)));             // clockwise
    classes[3].push_back(stroke_features(polyline({{0, 0}, {50, 80}, {100, 0}}, 10, 2.0, s)));    // v
  }
  return classes;
}

void expect_finite(const RubineModel& m) {
  for (const double v : m.precision.values) ASSERT_TRUE(std::isfinite(v));
  for (const double b : m.biases) ASSERT_TRUE(std::isfinite(b));
}

TEST(RubineClassifier, TrainsWithOneExamplePerClass) {
  const auto classes = four_classes(1);
  const RubineModel m = train_rubine(classes);
  expect_finite(m);
  for (std::size_t c = 0; c < classes.size(); ++c) EXPECT_EQ(classify_rubine(m, classes[c][0]).best, c);
}

// Two examples per class: 4 degrees of freedom for 13 features, so the pooled covariance is
// singular; the regularised one is not, and new strokes of each class are recognized.
TEST(RubineClassifier, TrainsWithASingularPooledCovariance) {
  const RubineModel m = train_rubine(four_classes(2));
  expect_finite(m);
  const auto test = four_classes(5, 7);
  for (std::size_t c = 0; c < test.size(); ++c)
    for (const FeatureVector& f : test[c]) {
      const RubineResult r = classify_rubine(m, f);
      EXPECT_EQ(r.best, c);
    }
}

TEST(RubineClassifier, IdenticalExamplesStillGiveAnInvertibleCovariance) {
  std::vector<std::vector<FeatureVector>> classes = four_classes(1);
  for (auto& list : classes) list.push_back(list.front());
  const RubineModel m = train_rubine(classes);
  expect_finite(m);
  EXPECT_EQ(classify_rubine(m, classes[2][0]).best, 2u);
}

TEST(RubineClassifier, AcceptsItsClassesAndRejectsAFarOutlier) {
  const RubineModel m = train_rubine(four_classes(8));
  const auto test = four_classes(4, 3);
  std::size_t accepted = 0, total = 0;
  for (const auto& list : test)
    for (const FeatureVector& f : list) {
      ++total;
      if (classify_rubine(m, f).accepted) ++accepted;
    }
  EXPECT_GE(accepted, total - 1);
  // A long slow zigzag is like none of them.
  const RubineResult far = classify_rubine(m, stroke_features(polyline({{0, 0}, {300, 20}, {0, 40}, {300, 60}, {0, 80}}, 30)));
  EXPECT_TRUE(far.outlier);
  EXPECT_FALSE(far.accepted);
}

TEST(RubineClassifier, ProbabilityIsOneOverTheSumOfExponentials) {
  const RubineModel m = train_rubine(four_classes(3));
  const RubineResult r = classify_rubine(m, four_classes(1, 9)[3][0]);
  double sum = 0.0;
  for (const double v : r.scores) sum += std::exp(v - r.scores[r.best]);
  EXPECT_NEAR(r.probability, 1.0 / sum, 1e-12);
  EXPECT_GT(r.probability, rubine_acceptance_probability);
}

TEST(RubineClassifier, OutlierLimitWidensForFewExamples) {
  EXPECT_DOUBLE_EQ(rubine_outlier_limit(1), 169.0);
  EXPECT_DOUBLE_EQ(rubine_outlier_limit(4), 84.5 * 1.25);
  EXPECT_GT(rubine_outlier_limit(2), rubine_outlier_limit(9));
}

TEST(RubineClassifier, LeavingOneOutMatchesTrainingWithoutIt) {
  auto classes = four_classes(3);
  const RubineStatistics all = rubine_statistics(classes);
  const FeatureVector removed = classes[1][2];
  const RubineStatistics fewer = without_example(all, 1, removed);
  classes[1].pop_back();
  const RubineStatistics direct = rubine_statistics(classes);
  for (std::size_t i = 0; i < direct.scatter.values.size(); ++i)
    EXPECT_NEAR(fewer.scatter.values[i], direct.scatter.values[i], 1e-9 * (1.0 + std::fabs(direct.scatter.values[i])));
  for (std::size_t i = 0; i < rubine_feature_count; ++i) EXPECT_NEAR(fewer.means[1][i], direct.means[1][i], 1e-9 * (1.0 + std::fabs(direct.means[1][i])));
  EXPECT_EQ(fewer.total, direct.total);
}

TEST(RubineClassifier, RefusesAnEmptyClass) {
  EXPECT_THROW(train_rubine({}), std::logic_error);
  EXPECT_THROW(train_rubine({{FeatureVector{}}, {}}), std::logic_error);
}

// The marginal over the geometric features is what inverting the covariance, keeping its
// geometric block and inverting that again gives, and it puts no weight on the time features.
TEST(RubineClassifier, WithoutTimeFeaturesIsTheMarginalOfTheSameClasses) {
  const RubineModel full = train_rubine(four_classes(6));
  const RubineModel shape = without_time_features(full);
  const auto covariance = invert_positive_definite(full.precision);
  ASSERT_TRUE(covariance.has_value());
  SquareMatrix geometric(rubine_feature_count);
  for (std::size_t i = 0; i < rubine_feature_count; ++i) geometric.at(i, i) = 1.0;
  for (std::size_t i = 0; i < first_time_feature; ++i)
    for (std::size_t j = 0; j < first_time_feature; ++j) geometric.at(i, j) = covariance->at(i, j);
  const auto expected = invert_positive_definite(geometric);
  ASSERT_TRUE(expected.has_value());
  for (std::size_t i = 0; i < first_time_feature; ++i)
    for (std::size_t j = 0; j < first_time_feature; ++j)
      EXPECT_NEAR(shape.precision.at(i, j), expected->at(i, j), 1e-6 * (1.0 + std::fabs(expected->at(i, j)))) << i << "," << j;
  for (std::size_t c = 0; c < shape.weights.size(); ++c)
    for (std::size_t t = first_time_feature; t < rubine_feature_count; ++t) EXPECT_EQ(shape.weights[c][t], 0.0);
}

TEST(RubineClassifier, WithoutTimeFeaturesAStrokesSpeedAndDurationChangeNothing) {
  const auto classes = four_classes(6);
  const RubineModel shape = without_time_features(train_rubine(classes));
  for (std::size_t c = 0; c < classes.size(); ++c) {
    FeatureVector slow = classes[c][0], burst = classes[c][0];
    slow[first_time_feature + 1] *= 20.0;   // drawn 20 times as slowly
    burst[first_time_feature] *= 1.0e6;     // samples 0.1 ms apart
    const RubineResult a = classify_rubine(shape, classes[c][0]), b = classify_rubine(shape, slow), d = classify_rubine(shape, burst);
    EXPECT_EQ(a.best, c);
    EXPECT_EQ(b.best, a.best);
    EXPECT_EQ(d.best, a.best);
    EXPECT_DOUBLE_EQ(b.mahalanobis, a.mahalanobis);
    EXPECT_DOUBLE_EQ(d.mahalanobis, a.mahalanobis);
  }
}

}  // namespace
}  // namespace sks::recognition
