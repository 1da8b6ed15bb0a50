#include "systems/recognition/gesture_eval.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::recognition {
namespace {

using test::circle;
using test::polyline;

std::vector<LabelledStroke> synthetic(int per_class) {
  std::vector<LabelledStroke> out;
  for (int e = 0; e < per_class; ++e) {
    const auto s = static_cast<std::uint64_t>(e + 1);
    out.push_back({"up", "a", "slow", polyline({{0, 100}, {0, 0}}, 10, 3.0, s)});
    out.push_back({"circle", "a", "slow", circle(50, 50, 40, 0.0, true, 40, 3.0, s)});
    out.push_back({"v", "a", "slow", polyline({{0, 0}, {50, 80}, {100, 0}}, 10, 3.0, s)});
  }
  return out;
}

TEST(GestureEval, CountsEveryTestStrokeOfEverySplit) {
  EvalOptions o;
  o.k = 2;
  o.splits = 4;
  const EvalResult r = evaluate(synthetic(5), o);
  EXPECT_EQ(r.trials, 4u * 3u * 3u);
  EXPECT_EQ(r.correct, r.trials);
  EXPECT_EQ(r.rejected, 0u);
  EXPECT_TRUE(r.confusions.empty());
}

TEST(GestureEval, SplitsDependOnlyOnTheSeed) {
  EvalOptions o;
  o.k = 1;
  o.splits = 3;
  o.kind = RecognizerKind::rubine;
  const EvalResult a = evaluate(synthetic(4), o);
  const EvalResult b = evaluate(synthetic(4), o);
  EXPECT_EQ(a.correct, b.correct);
}

TEST(GestureEval, UnseenClassesAreShownToTheOtherClasses) {
  EvalOptions o;
  o.k = 2;
  o.splits = 2;
  o.reject = true;
  o.unseen = true;
  const EvalResult r = evaluate(synthetic(4), o);
  EXPECT_EQ(r.unseen_trials, 2u * 3u * 4u);
  EXPECT_GT(r.unseen_rejection_rate(), 0.5);
}

TEST(GestureEval, RefusesKAsLargeAsAClass) {
  EvalOptions o;
  o.k = 4;
  EXPECT_THROW(evaluate(synthetic(4), o), GestureFileError);
}

// The development data ($1 unistroke logs, five subjects) when ../shared is there. Floors lie a
// little below what was measured with these seeds (in the comments), so that a change that makes
// recognition worse fails here.
class DevelopmentData : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::filesystem::path dir = std::filesystem::path(SKETCHSTAGE_SHARED_DATA_DIR) / "gestures";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no development gesture data at " << dir.string();
    for (const std::string& file : gesture_files(dir.string())) {
      auto more = read_labelled_strokes(file);
      strokes_.insert(strokes_.end(), more.begin(), more.end());
    }
  }

  EvalResult run(RecognizerKind kind, std::size_t k, bool reject = false, bool unseen = false) const {
    EvalOptions o;
    o.k = k;
    o.splits = 10;
    o.kind = kind;
    o.reject = reject;
    o.unseen = unseen;
    return evaluate(strokes_, o);
  }

  std::vector<LabelledStroke> strokes_;
};

// The target: fewer errors than Protractor at every k, three quarters of them where the
// test strokes are many enough to tell (at k = 9 there are 2,400, and both err on the same handful
// of strokes that look like another class).
TEST_F(DevelopmentData, CombinedAccuracyFloorsAndFewerErrorsThanProtractor) {
  const double floors[] = {0.988, 0.994, 0.995, 0.995, 0.996};  // measured 99.18, 99.66, 99.73, 99.72, 99.83%
  const std::size_t ks[] = {1, 2, 3, 5, 9};
  for (std::size_t i = 0; i < 5; ++i) {
    const EvalResult combined = run(RecognizerKind::combined, ks[i]);
    const EvalResult protractor = run(RecognizerKind::protractor, ks[i]);
    EXPECT_GE(combined.accuracy(), floors[i]) << "k " << ks[i];
    const std::size_t errors = combined.trials - combined.correct, protractor_errors = protractor.trials - protractor.correct;
    EXPECT_LT(errors, protractor_errors) << "k " << ks[i];
    if (ks[i] < 9) {
      EXPECT_LE(4 * errors, 3 * protractor_errors) << "k " << ks[i];
    }
  }
}

TEST_F(DevelopmentData, RubineAloneAtFiveExamples) {
  EXPECT_GE(run(RecognizerKind::rubine, 5).accuracy(), 0.982);  // measured 98.52%
}

TEST_F(DevelopmentData, RejectionKeepsValidStrokesAndFiltersUnseenClasses) {
  const EvalResult three = run(RecognizerKind::combined, 3, true, true);
  EXPECT_LE(three.rejection_rate(), 0.015);          // measured 0.98%
  EXPECT_GE(three.unseen_rejection_rate(), 0.65);    // measured 69.7%
  const EvalResult five = run(RecognizerKind::combined, 5, true, true);
  EXPECT_LE(five.rejection_rate(), 0.025);           // measured 1.55%
  EXPECT_GE(five.unseen_rejection_rate(), 0.80);     // measured 85.0%
}

}  // namespace
}  // namespace sks::recognition
