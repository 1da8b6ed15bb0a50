#include "systems/recognition/gesture_recognizer.hpp"

#include <array>
#include <cmath>
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "systems/recognition/stroke_timing.hpp"

namespace sks::recognition {

namespace {

// The unit of squared template distances: their mean within classes (mean^2 + spread^2), else
// the square of half the mean distance between classes.
double template_unit_squared(const TemplateModel& t) {
  if (t.within_class_distance > 0.0) return t.within_class_distance * t.within_class_distance + t.within_class_spread * t.within_class_spread;
  const double half = t.between_class_distance > 0.0 ? 0.5 * t.between_class_distance : 1.0;
  return half * half;
}

// Rubine's squared distance to every class: d_c^2 = f.P.f - 2 v_c, one quadratic form for all.
std::vector<double> rubine_distances(const RubineModel& m, const FeatureVector& f) {
  double quadratic = 0.0;
  for (std::size_t i = 0; i < rubine_feature_count; ++i)
    for (std::size_t j = 0; j < rubine_feature_count; ++j) quadratic += f[i] * m.precision.at(i, j) * f[j];
  std::vector<double> d(m.weights.size());
  for (std::size_t c = 0; c < d.size(); ++c) {
    double v = m.biases[c];
    for (std::size_t i = 0; i < rubine_feature_count; ++i) v += m.weights[c][i] * f[i];
    d[c] = quadratic - 2.0 * v;
  }
  return d;
}

// The least warping distance from class c's examples to the candidate, or a value above
// `give_up_above` when it is larger. Warping re-ranks the examples nearest in position: the
// template's nearest one (`first` is its distance) and the next warping_candidates - 1 by position
// term; one further away in position is not the warping's nearest either (on the development data,
// warping every example instead changes no result), and this bounds the cost per class.
double nearest_warping(const TemplateModel& m, std::size_t c, std::size_t template_nearest, double first, const StrokeShape& candidate,
                       double give_up_above, const std::vector<double>& position_terms) {
  const auto& examples = m.classes[c].examples;
  std::array<std::size_t, warping_candidates - 1> next;
  std::size_t count = 0;
  for (std::size_t e = 0; e < examples.size(); ++e) {
    if (e == template_nearest) continue;
    // Insertion into the short list, kept in order of position term (ties: the earlier example).
    std::size_t at = count;
    while (at > 0 && position_terms[e] < position_terms[next[at - 1]]) --at;
    if (at >= next.size()) continue;
    for (std::size_t k = std::min(count, next.size() - 1); k > at; --k) next[k] = next[k - 1];
    next[at] = e;
    count = std::min(count + 1, next.size());
  }
  double nearest = first;
  for (std::size_t k = 0; k < count; ++k)
    nearest = std::min(nearest, warping_distance(m, c, examples[next[k]], candidate, std::min(nearest, give_up_above)));
  return nearest;
}

// The second smallest of `bounds` over the classes other than `c`: a class whose score is above it
// has two others nearer.
double second_smallest_other(const std::vector<double>& bounds, std::size_t c) {
  double least = std::numeric_limits<double>::infinity(), second = least;
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (i == c) continue;
    if (bounds[i] < least) {
      second = least;
      least = bounds[i];
    } else if (bounds[i] < second) {
      second = bounds[i];
    }
  }
  return second;
}

// The shape part of the combined decision. score[c]: class c's template distance squared plus
// its warping distance, each over its unit, for every class that can still be one of the two
// nearest; the others are left infinite, and so is template[c] where it was not needed.
struct ShapeScores {
  std::vector<double> score;
  std::vector<double> template_distance;
};

// Most of the cost is in the template's direction fits and in the warping, so both are done only
// for classes that can still be one of the two nearest. Classes go in order of their position
// terms (a lower bound of the whole score); the first two give the first bounds, and each class
// after gives up as soon as two other classes are sure to be nearer.
ShapeScores shape_scores(const TemplateModel& m, const StrokeShape& candidate) {
  const double template_scale = template_unit_squared(m), warping_scale = warping_unit(m);
  const std::size_t classes = m.classes.size();
  constexpr double unknown = std::numeric_limits<double>::infinity();
  ShapeScores out{std::vector<double>(classes, unknown), std::vector<double>(classes, unknown)};
  std::vector<std::vector<double>> terms(classes);
  std::vector<double> lower(classes), bound(classes, unknown), first(classes, unknown), base(classes, unknown);
  std::vector<std::size_t> order(classes), nearest(classes, 0);
  for (std::size_t c = 0; c < classes; ++c) {
    terms[c] = position_terms(m.classes[c], candidate);
    lower[c] = *std::min_element(terms[c].begin(), terms[c].end()) / template_scale;
    order[c] = c;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lower[a] < lower[b]; });
  const auto match = [&](std::size_t c) {
    const ClassMatch t = match_class(m.classes[c], candidate, terms[c]);
    out.template_distance[c] = t.distance;
    nearest[c] = t.example;
    base[c] = t.distance * t.distance / template_scale;
  };
  for (std::size_t i = 0; i < order.size() && i < 2; ++i) {
    const std::size_t c = order[i];
    match(c);
    first[c] = warping_distance(m, c, m.classes[c].examples[nearest[c]], candidate, unknown);
    bound[c] = base[c] + first[c] / warping_scale;
  }
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::size_t c = order[i];
    const double others = second_smallest_other(bound, c);
    if (lower[c] >= others) {
      if (i >= 2) break;  // later classes lie further still
      continue;
    }
    if (i >= 2) match(c);
    if (base[c] >= others) continue;
    const double room = (others - base[c]) * warping_scale;
    if (i >= 2) first[c] = warping_distance(m, c, m.classes[c].examples[nearest[c]], candidate, room);
    out.score[c] = base[c] + nearest_warping(m, c, nearest[c], first[c], candidate, room, terms[c]) / warping_scale;
    bound[c] = std::min(bound[c], out.score[c]);
  }
  return out;
}

// Each recognizer's errors when its own training examples are left out one at a time, Laplace
// smoothed: Rubine's distance counts in the proportion template errors / Rubine errors (at most 1),
// so a recognizer that errs more on this user's own strokes has less say, times the share of
// measured degrees of freedom in Rubine's regularised covariance (how much of it is data).
double choose_fusion_weight(const std::vector<std::vector<FeatureVector>>& features, const RubineStatistics& statistics,
                            const std::vector<double>& pairwise, bool examples_timed) {
  for (const auto& list : features)
    if (list.size() < 2) return 0.0;
  const std::size_t classes = features.size();
  std::size_t n = 0;
  for (const auto& list : features) n += list.size();
  std::size_t template_errors = 0, rubine_errors = 0, row = 0;
  for (std::size_t c = 0; c < classes; ++c)
    for (const FeatureVector& f : features[c]) {
      std::vector<double> template_d(classes, std::numeric_limits<double>::infinity());
      std::size_t column = 0;
      for (std::size_t cj = 0; cj < classes; ++cj)
        for (std::size_t e = 0; e < features[cj].size(); ++e, ++column)
          if (column != row) template_d[cj] = std::min(template_d[cj], pairwise[row * n + column]);
      const RubineModel left_out = rubine_model(without_example(statistics, c, f));
      const std::vector<double> rubine_d = rubine_distances(examples_timed ? left_out : without_time_features(left_out), f);
      for (std::size_t cj = 0; cj < classes; ++cj) {
        if (cj == c) continue;
        if (template_d[cj] <= template_d[c]) {
          ++template_errors;
          break;
        }
      }
      for (std::size_t cj = 0; cj < classes; ++cj) {
        if (cj == c) continue;
        if (rubine_d[cj] <= rubine_d[c]) {
          ++rubine_errors;
          break;
        }
      }
      ++row;
    }
  const double measured = static_cast<double>(n - classes);
  const double share = measured / (measured + static_cast<double>(rubine_feature_count) + 2.0);
  return share * std::min(1.0, static_cast<double>(template_errors + 1) / static_cast<double>(rubine_errors + 1));
}

}  // namespace

GestureRecognizer train_recognizer(const std::vector<std::string>& class_names,
                                   const std::vector<std::vector<StrokePoints>>& examples, bool examples_timed) {
  if (class_names.size() != examples.size()) throw std::logic_error("train_recognizer: names and examples differ in number");
  GestureRecognizer r;
  r.class_names = class_names;
  std::vector<std::vector<FeatureVector>> features;
  std::vector<std::vector<StrokeShape>> shapes;
  for (const auto& list : examples) {
    auto& f = features.emplace_back();
    auto& s = shapes.emplace_back();
    for (const StrokePoints& stroke : list) {
      f.push_back(stroke_features(stroke));
      s.push_back(make_stroke_shape(stroke));
    }
  }
  const RubineStatistics statistics = rubine_statistics(features);
  r.rubine = rubine_model(statistics);
  r.rubine_without_time = without_time_features(r.rubine);
  r.examples_timed = examples_timed;
  std::vector<double> pairwise;
  r.templates = train_template_shapes(shapes, &pairwise);
  r.fusion_weight = choose_fusion_weight(features, statistics, pairwise, examples_timed);
  r.protractor = train_protractor(examples);
  return r;
}

const RubineModel& rubine_for(const GestureRecognizer& recognizer, const StrokePoints& points) {
  return recognizer.examples_timed && timing_is_trustworthy(points) ? recognizer.rubine : recognizer.rubine_without_time;
}

Recognition recognize(const GestureRecognizer& recognizer, const StrokePoints& points, RecognizerKind kind) {
  Recognition out;
  if (kind == RecognizerKind::rubine) {
    const RubineResult r = classify_rubine(rubine_for(recognizer, points), stroke_features(points));
    out.best = r.best;
    out.score = r.probability;
    out.accepted = r.accepted;
    return out;
  }
  if (kind == RecognizerKind::protractor) {
    const ProtractorResult p = classify_protractor(recognizer.protractor, points);
    out.best = p.best;
    out.score = p.similarity;
    out.accepted = true;
    return out;
  }
  const StrokeShape candidate = make_stroke_shape(points);
  if (kind == RecognizerKind::templates) {
    const TemplateResult t = classify_template(recognizer.templates, candidate);
    out.best = t.best;
    out.score = t.distance;
    out.accepted = t.accepted;
    return out;
  }
  const ShapeScores scores = shape_scores(recognizer.templates, candidate);
  const std::vector<double>& shape = scores.score;
  std::size_t best = 0;
  for (std::size_t c = 1; c < shape.size(); ++c)
    if (shape[c] < shape[best]) best = c;
  std::size_t second = best == 0 ? 1 : 0;
  for (std::size_t c = 0; c < shape.size(); ++c)
    if (c != best && shape[c] < shape[second]) second = c;
  // Rubine only arbitrates between the two nearest shapes: where they are clearly apart, its
  // features (which err more) are not allowed to overrule them.
  const std::vector<double> rubine_d = rubine_distances(rubine_for(recognizer, points), stroke_features(points));
  const double weight = recognizer.fusion_weight / static_cast<double>(rubine_feature_count);
  out.best = best;
  out.score = shape[best] + weight * rubine_d[best];
  if (second < shape.size() && std::isfinite(shape[second])) {
    const double other = shape[second] + weight * rubine_d[second];
    if (other < out.score) {
      out.best = second;
      out.score = other;
    }
  }
  out.accepted = scores.template_distance[out.best] <= template_rejection_limit(recognizer.templates);
  return out;
}

}  // namespace sks::recognition
