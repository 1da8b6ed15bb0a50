#include "systems/recognition/rubine_classifier.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/core/portable_math.hpp"

namespace sks::recognition {

namespace {

constexpr std::size_t feature_count = rubine_feature_count;
constexpr double prior_degrees = static_cast<double>(feature_count) + 2.0;

}  // namespace

RubineStatistics rubine_statistics(const std::vector<std::vector<FeatureVector>>& examples) {
  if (examples.empty()) throw std::logic_error("train_rubine: no classes");
  RubineStatistics st;
  FeatureVector grand{};
  for (const auto& list : examples) {
    if (list.empty()) throw std::logic_error("train_rubine: a class without examples");
    FeatureVector mean{};
    for (const FeatureVector& f : list)
      for (std::size_t i = 0; i < feature_count; ++i) mean[i] += f[i];
    for (std::size_t i = 0; i < feature_count; ++i) {
      grand[i] += mean[i];
      mean[i] /= static_cast<double>(list.size());
    }
    st.means.push_back(mean);
    st.counts.push_back(list.size());
    st.total += list.size();
  }
  for (double& g : grand) g /= static_cast<double>(st.total);
  for (std::size_t c = 0; c < examples.size(); ++c)
    for (const FeatureVector& f : examples[c])
      for (std::size_t i = 0; i < feature_count; ++i) {
        const double di = f[i] - st.means[c][i];
        st.total_scatter[i] += (f[i] - grand[i]) * (f[i] - grand[i]);
        for (std::size_t j = 0; j < feature_count; ++j) st.scatter.at(i, j) += di * (f[j] - st.means[c][j]);
      }
  return st;
}

RubineStatistics without_example(const RubineStatistics& st, std::size_t c, const FeatureVector& f) {
  if (st.counts[c] < 2) throw std::logic_error("without_example: the class's only example");
  RubineStatistics out = st;
  const double n = static_cast<double>(st.counts[c]);
  FeatureVector d{};
  for (std::size_t i = 0; i < feature_count; ++i) d[i] = f[i] - st.means[c][i];
  // Removing x from a group of n with mean m: the scatter loses n / (n - 1) (x - m)(x - m)^T.
  const double factor = n / (n - 1.0);
  for (std::size_t i = 0; i < feature_count; ++i) {
    out.means[c][i] = (n * st.means[c][i] - f[i]) / (n - 1.0);
    for (std::size_t j = 0; j < feature_count; ++j) out.scatter.at(i, j) -= factor * d[i] * d[j];
  }
  out.counts[c] -= 1;
  out.total -= 1;
  return out;
}

RubineModel rubine_model(const RubineStatistics& st) {
  RubineModel model;
  model.means = st.means;
  model.counts = st.counts;
  const double dof = static_cast<double>(st.total - st.means.size());
  const double total_dof = static_cast<double>(std::max<std::size_t>(st.total, 2) - 1);
  // The shrinkage target: each feature's own pooled variance, or with no within-class data the
  // variance of all examples. Each is at least 1% of the feature's spread over all examples: a
  // feature that hardly varied within the few examples (every one drawn at the same speed, say)
  // would otherwise outweigh all the others.
  SquareMatrix covariance(feature_count);
  for (std::size_t i = 0; i < feature_count; ++i) {
    const double spread = st.total_scatter[i] / total_dof;
    double target = dof > 0.0 ? st.scatter.at(i, i) / dof : spread;
    target = std::max({target, 1e-2 * spread, 1e-12});
    for (std::size_t j = 0; j < feature_count; ++j) covariance.at(i, j) = st.scatter.at(i, j) / (dof + prior_degrees);
    covariance.at(i, i) = target;
  }
  const auto inverse = invert_positive_definite(covariance);
  if (!inverse) throw std::logic_error("train_rubine: regularised covariance not positive definite");
  model.degrees_of_freedom = dof + prior_degrees;
  // With no within-class degrees of freedom the covariance is the spread of all examples, not an
  // estimate of the within-class one, so there is no estimation bias to correct.
  const double correction =
      dof > 0.0 ? (model.degrees_of_freedom - static_cast<double>(feature_count) - 1.0) / model.degrees_of_freedom : 1.0;
  model.precision = *inverse;
  for (double& v : model.precision.values) v *= correction;
  compute_evaluators(model);
  return model;
}

RubineModel train_rubine(const std::vector<std::vector<FeatureVector>>& examples) { return rubine_model(rubine_statistics(examples)); }

void compute_evaluators(RubineModel& model) {
  model.weights.clear();
  model.biases.clear();
  for (const FeatureVector& mean : model.means) {
    FeatureVector w{};
    double bias = 0.0;
    for (std::size_t i = 0; i < feature_count; ++i) {
      for (std::size_t j = 0; j < feature_count; ++j) w[i] += model.precision.at(i, j) * mean[j];
      bias += w[i] * mean[i];
    }
    model.weights.push_back(w);
    model.biases.push_back(-0.5 * bias);
  }
}

RubineModel without_time_features(const RubineModel& model) {
  constexpr std::size_t t0 = first_time_feature, t1 = first_time_feature + 1;
  const SquareMatrix& p = model.precision;
  // P_tt is 2 x 2 and positive definite (a block of a positive definite matrix): its inverse in closed form.
  const double a = p.at(t0, t0), b = p.at(t0, t1), d = p.at(t1, t1);
  const double det = a * d - b * b;
  if (!(det > 0.0)) throw std::logic_error("without_time_features: the time block of the precision is not positive definite");
  const double inv00 = d / det, inv01 = -b / det, inv11 = a / det;
  RubineModel out = model;
  SquareMatrix marginal(feature_count);
  for (std::size_t i = 0; i < t0; ++i)
    for (std::size_t j = 0; j < t0; ++j) {
      const double pi0 = p.at(i, t0), pi1 = p.at(i, t1), pj0 = p.at(j, t0), pj1 = p.at(j, t1);
      marginal.at(i, j) = p.at(i, j) - (pi0 * (inv00 * pj0 + inv01 * pj1) + pi1 * (inv01 * pj0 + inv11 * pj1));
    }
  out.precision = marginal;
  compute_evaluators(out);
  return out;
}

double rubine_outlier_limit(std::size_t count) {
  const double f = static_cast<double>(feature_count);
  return 0.5 * f * f * (1.0 + 1.0 / static_cast<double>(std::max<std::size_t>(count, 1)));
}

RubineResult classify_rubine(const RubineModel& model, const FeatureVector& features) {
  RubineResult result;
  result.scores.resize(model.weights.size());
  for (std::size_t c = 0; c < model.weights.size(); ++c) {
    double v = model.biases[c];
    for (std::size_t i = 0; i < feature_count; ++i) v += model.weights[c][i] * features[i];
    result.scores[c] = v;
    if (v > result.scores[result.best]) result.best = c;
  }
  double sum = 0.0;
  for (const double v : result.scores) sum += portable_exp(v - result.scores[result.best]);
  result.probability = 1.0 / sum;
  FeatureVector d{};
  for (std::size_t i = 0; i < feature_count; ++i) d[i] = features[i] - model.means[result.best][i];
  for (std::size_t i = 0; i < feature_count; ++i)
    for (std::size_t j = 0; j < feature_count; ++j) result.mahalanobis += d[i] * model.precision.at(i, j) * d[j];
  result.outlier = result.mahalanobis > rubine_outlier_limit(model.counts[result.best]);
  result.accepted = result.probability >= rubine_acceptance_probability && !result.outlier;
  return result;
}

}  // namespace sks::recognition
