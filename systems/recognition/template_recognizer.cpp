#include "systems/recognition/template_recognizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sks::recognition {

namespace {

// The squared chord distance between two unit vectors of this cosine similarity: no sqrt, since
// only the sum of two of them is ever rooted.
double chord_squared(double similarity) { return std::max(0.0, 2.0 - 2.0 * similarity); }

double similarity(const RotationFit& fit, bool any_rotation) {
  return any_rotation ? similarity_any_rotation(fit) : similarity_within_45_degrees(fit);
}

// Mean nearest warping distance within classes; between classes only when no class has two
// examples (it costs all n^2 pairs, and only then is it the unit).
void measure_warping(TemplateModel& model, const std::vector<const StrokeShape*>& all, const std::vector<std::size_t>& class_of) {
  const std::size_t n = all.size();
  const bool within = n > model.classes.size();
  double total = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || (class_of[j] == class_of[i]) != within) continue;
      nearest = std::min(nearest, warping_distance(model, class_of[j], *all[j], *all[i], nearest));
    }
    if (std::isfinite(nearest)) {
      total += nearest;
      ++count;
    }
  }
  if (count == 0) return;
  (within ? model.within_class_warping : model.between_class_warping) = total / static_cast<double>(count);
}

}  // namespace

double warping_distance(const TemplateModel& model, std::size_t c, const StrokeShape& stored, const StrokeShape& candidate,
                        double give_up_above) {
  const Rotation r = model.classes[c].rotation_invariant ? best_rotation(rotation_fit(stored.positions, candidate.positions)) : Rotation{};
  return direction_warping(stored.steps, candidate.steps, r, give_up_above);
}

double warping_unit(const TemplateModel& model) {
  if (model.within_class_warping > 0.0) return model.within_class_warping;
  if (model.between_class_warping > 0.0) return 0.5 * model.between_class_warping;
  return 1.0;
}

double fit_distance(const RotationFit& p, const RotationFit& d, bool any_rotation) {
  return std::sqrt(chord_squared(similarity(p, any_rotation)) + chord_squared(similarity(d, any_rotation)));
}

double shape_distance(const StrokeShape& stored, const StrokeShape& candidate, bool any_rotation) {
  return fit_distance(rotation_fit(stored.positions, candidate.positions), rotation_fit(stored.directions, candidate.directions), any_rotation);
}

TemplateModel train_template_shapes(const std::vector<std::vector<StrokeShape>>& examples, std::vector<double>* pairwise) {
  if (examples.empty()) throw std::logic_error("train_templates: no classes");
  TemplateModel model;
  std::vector<std::size_t> class_of;
  std::vector<const StrokeShape*> all;
  for (const auto& list : examples) {
    if (list.empty()) throw std::logic_error("train_templates: a class without examples");
    model.classes.push_back({list, false});
  }
  for (std::size_t c = 0; c < model.classes.size(); ++c)
    for (const StrokeShape& e : model.classes[c].examples) {
      class_of.push_back(c);
      all.push_back(&e);
    }
  const std::size_t n = all.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n && class_of[j] == class_of[i]; ++j)
      if (best_rotation_beyond_45_degrees(rotation_fit(all[i]->positions, all[j]->positions)))
        model.classes[class_of[i]].rotation_invariant = true;
  // One rotation fit per pair serves both directions: a is symmetric and |b| is too, so the
  // distance differs only by the stored class's rotation rule.
  std::vector<double> d(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const RotationFit p = rotation_fit(all[i]->positions, all[j]->positions);
      const RotationFit q = rotation_fit(all[i]->directions, all[j]->directions);
      const bool invariant_i = model.classes[class_of[i]].rotation_invariant;
      const bool invariant_j = model.classes[class_of[j]].rotation_invariant;
      d[i * n + j] = fit_distance(p, q, invariant_j);
      d[j * n + i] = invariant_i == invariant_j ? d[i * n + j] : fit_distance(p, q, invariant_i);
    }
  double within = 0.0, within_squares = 0.0, between = 0.0;
  std::size_t within_count = 0, between_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double nearest_same = std::numeric_limits<double>::infinity();
    double nearest_other = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double& nearest = class_of[j] == class_of[i] ? nearest_same : nearest_other;
      nearest = std::min(nearest, d[i * n + j]);
    }
    if (std::isfinite(nearest_same)) {
      within += nearest_same;
      within_squares += nearest_same * nearest_same;
      ++within_count;
    }
    if (std::isfinite(nearest_other)) {
      between += nearest_other;
      ++between_count;
    }
  }
  if (within_count > 0) {
    const double count = static_cast<double>(within_count);
    model.within_class_distance = within / count;
    model.within_class_spread = std::sqrt(std::max(0.0, within_squares / count - model.within_class_distance * model.within_class_distance));
  }
  if (between_count > 0) model.between_class_distance = between / static_cast<double>(between_count);
  measure_warping(model, all, class_of);
  if (pairwise) *pairwise = std::move(d);
  return model;
}

TemplateModel train_templates(const std::vector<std::vector<StrokePoints>>& examples) {
  std::vector<std::vector<StrokeShape>> shapes;
  for (const auto& list : examples) {
    auto& out = shapes.emplace_back();
    for (const StrokePoints& s : list) out.push_back(make_stroke_shape(s));
  }
  return train_template_shapes(shapes, nullptr);
}

double template_rejection_limit(const TemplateModel& model) {
  if (model.within_class_distance > 0.0) return model.within_class_distance + template_spread_factor * model.within_class_spread;
  return template_between_factor * model.between_class_distance;
}

std::vector<double> position_terms(const TemplateClass& c, const StrokeShape& candidate) {
  std::vector<double> terms(c.examples.size());
  for (std::size_t i = 0; i < c.examples.size(); ++i)
    terms[i] = chord_squared(similarity(rotation_fit(c.examples[i].positions, candidate.positions), c.rotation_invariant));
  return terms;
}

// The direction term only adds, so an example whose position term alone is no nearer than the
// class's best so far cannot win: its direction fit is skipped. The result is exact.
ClassMatch match_class(const TemplateClass& c, const StrokeShape& candidate, std::span<const double> position_terms) {
  double best_squared = std::numeric_limits<double>::infinity();
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < c.examples.size(); ++i) {
    if (position_terms[i] >= best_squared) continue;
    const double both =
        position_terms[i] + chord_squared(similarity(rotation_fit(c.examples[i].directions, candidate.directions), c.rotation_invariant));
    if (both < best_squared) {
      best_squared = both;
      nearest = i;
    }
  }
  return {std::sqrt(best_squared), nearest};
}

TemplateResult classify_template(const TemplateModel& model, const StrokeShape& candidate) {
  TemplateResult result;
  result.class_distances.resize(model.classes.size());
  result.nearest_examples.resize(model.classes.size());
  for (std::size_t c = 0; c < model.classes.size(); ++c) {
    const ClassMatch n = match_class(model.classes[c], candidate, position_terms(model.classes[c], candidate));
    result.class_distances[c] = n.distance;
    result.nearest_examples[c] = n.example;
    if (result.class_distances[c] < result.class_distances[result.best]) result.best = c;
  }
  result.distance = result.class_distances[result.best];
  result.accepted = result.distance <= template_rejection_limit(model);
  return result;
}

}  // namespace sks::recognition
