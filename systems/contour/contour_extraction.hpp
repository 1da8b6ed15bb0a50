#pragma once
// Face of systems/contour (tests/house_rules_test.cpp lists it): other capabilities may include it.
// Full extraction of the contour from the field: coarse marching squares (cells of half the
// smallest weight) for topology, damped Newton projection onto F = 1, arc-length resampling at a
// spacing that follows the smallest feature, and a last Newton step.

#include <vector>

#include "components/contour.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

struct ExtractionSettings {
  double max_spacing = 2.0;        // pixels between samples, at most
  double spacing_per_weight = 0.3;  // and at most this fraction of the smallest weight
  double max_lattice_nodes = 4.0e6;    // bounds on the work for absurd documents
  std::size_t max_samples_per_loop = 200000;
};

double sample_spacing(const SkeletonField& field, const ExtractionSettings& settings = {});

// The marching-squares cell: half the smallest weight, grown if the lattice would exceed its bound.
double lattice_cell(const SkeletonField& field, const ExtractionSettings& settings = {});

// Moves p onto F = 1 by `steps` Newton steps, each at most `max_step` pixels long.
glm::dvec2 project_onto_contour(const SkeletonField& field, glm::dvec2 p, int steps, double max_step);

// Loops in marching-squares order; `spacing` receives the arc length between samples.
std::vector<ContourLoop> extract_contour(const SkeletonField& field, float& spacing,
                                         const ExtractionSettings& settings = {});

// Follows a skeleton that changed a little (a tick of a stroke) from the previous contour: each
// loop's samples are pulled onto the new iso-line (a damped Newton step), resampled by arc
// length and projected once more: two field samples per contour sample, whatever the skeleton's
// size. Topology changes (parts merging, holes opening) are left to the full
// extraction that ends each operation.
void track_contour(const SkeletonField& field, Contour& contour, const ExtractionSettings& settings = {});

// An open piece of a contour resampled by arc length: its two ends kept, the points between
// evenly spaced at about `spacing` (the run's own count while its spacing is within half to twice that).
std::vector<glm::dvec2> resample_open_run(const std::vector<glm::dvec2>& run, double spacing);

// Signed area, positive for outer loops (inside on the left), negative for holes.
double signed_area(const std::vector<glm::vec2>& loop);

}  // namespace sks::contour
