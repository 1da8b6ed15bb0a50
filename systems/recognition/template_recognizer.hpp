#pragma once
// A nearest-template recognizer of the $1 / Protractor family. Orientation is decided per class
// from its examples: a class whose examples all lie within 45 degrees of each other is matched
// only within +-45 degrees (an up stroke is not a rotated down stroke); a class drawn in several
// orientations is matched at any rotation. A class with one example is taken as drawn.
//
// Rejection compares the distance to the nearest template with how far a class's examples lie
// from each other (leave-one-out), so the limit follows the user's own consistency.

#include <cstddef>
#include <span>
#include <vector>

#include "systems/recognition/direction_warping.hpp"
#include "systems/recognition/stroke_template.hpp"

namespace sks::recognition {

// A stroke is rejected when it lies further from its nearest template than the mean leave-one-out
// distance within classes plus three of its standard deviations; with one example per class, when
// it is further than this fraction of the mean distance between classes.
inline constexpr double template_spread_factor = 3.0;
inline constexpr double template_between_factor = 0.5;

struct TemplateClass {
  std::vector<StrokeShape> examples;
  bool rotation_invariant = false;
};

struct TemplateModel {
  std::vector<TemplateClass> classes;
  // Mean distance from an example to the nearest other example of its class; 0 when no class has
  // two examples.
  double within_class_distance = 0.0;
  double within_class_spread = 0.0;  // the standard deviation of those distances
  // Mean distance from an example to the nearest example of another class.
  double between_class_distance = 0.0;
  // The same two means for direction_warping (the between-class one only when no class has two
  // examples): the unit in which the combined decision counts warping distances.
  double within_class_warping = 0.0;
  double between_class_warping = 0.0;
};

struct TemplateResult {
  std::size_t best = 0;
  double distance = 0.0;                  // to the nearest template (see shape_distance)
  std::vector<double> class_distances;    // per class, to its nearest example
  std::vector<std::size_t> nearest_examples;  // per class, which example that is
  bool accepted = false;
};

// The distance between two strokes: the chord distances between their unit position vectors and
// between their unit direction vectors, each at its best rotation (within +-45 degrees unless
// `any_rotation`), added in squares.
double shape_distance(const StrokeShape& stored, const StrokeShape& candidate, bool any_rotation);
// The same from the two rotation fits (positions, directions).
double fit_distance(const RotationFit& positions, const RotationFit& directions, bool any_rotation);

// Throws std::logic_error for no classes or a class without examples.
TemplateModel train_templates(const std::vector<std::vector<StrokePoints>>& examples);
// `pairwise`, when given, receives the n x n distances between all examples in class order, row
// the candidate, column the stored example (by the stored example's class's rotation rule).
TemplateModel train_template_shapes(const std::vector<std::vector<StrokeShape>>& examples, std::vector<double>* pairwise);

TemplateResult classify_template(const TemplateModel& model, const StrokeShape& candidate);

// classify_template one class at a time, for a caller that needs only some classes exactly: the
// position term of each example (its squared chord distance at the class's rotation; their least
// is a lower bound of the class's squared distance), and then the nearest example from them.
struct ClassMatch {
  double distance = 0.0;
  std::size_t example = 0;
};
std::vector<double> position_terms(const TemplateClass& c, const StrokeShape& candidate);
ClassMatch match_class(const TemplateClass& c, const StrokeShape& candidate, std::span<const double> position_terms);

// direction_warping from `stored` of class `c` to `candidate`, turned by the class's rotation rule.
double warping_distance(const TemplateModel& model, std::size_t c, const StrokeShape& stored, const StrokeShape& candidate,
                        double give_up_above);
// The unit of warping distances: the within-class mean, else half the between-class mean, else 1.
double warping_unit(const TemplateModel& model);

// The largest distance to the nearest template that is still accepted.
double template_rejection_limit(const TemplateModel& model);

}  // namespace sks::recognition
