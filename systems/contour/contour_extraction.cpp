#include "systems/contour/contour_extraction.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "systems/contour/marching_squares.hpp"

namespace sks::contour {

namespace {

constexpr int newton_steps_before_resampling = 1;
constexpr int newton_steps_after_resampling = 2;
constexpr std::size_t min_samples_per_loop = 8;
// The previous contour is already close: one step pulls it to the new iso-line, one more after
// resampling puts the new samples on it (the test checks 0.02 px over a minute of a stroke).
constexpr int tracking_steps_before_resampling = 1;
constexpr int tracking_steps_after_resampling = 1;

std::vector<glm::dvec2> resample_by_arc_length(const std::vector<glm::dvec2>& loop, double spacing, std::size_t max_count) {
  const std::size_t n = loop.size();
  std::vector<double> cumulative(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) cumulative[i + 1] = cumulative[i] + glm::length(loop[(i + 1) % n] - loop[i]);
  const double perimeter = cumulative[n];
  const std::size_t count = std::clamp(static_cast<std::size_t>(std::ceil(perimeter / spacing)), min_samples_per_loop,
                                       std::max(max_count, min_samples_per_loop));
  const double step = perimeter / static_cast<double>(count);
  std::vector<glm::dvec2> out;
  out.reserve(count);
  std::size_t segment = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double s = step * static_cast<double>(k);
    while (segment + 1 < n && cumulative[segment + 1] < s) ++segment;
    const double length = cumulative[segment + 1] - cumulative[segment];
    const double t = length > 0.0 ? (s - cumulative[segment]) / length : 0.0;
    out.push_back(loop[segment] + t * (loop[(segment + 1) % n] - loop[segment]));
  }
  return out;
}

}  // namespace

double sample_spacing(const SkeletonField& field, const ExtractionSettings& settings) {
  return std::max(0.25, std::min(settings.max_spacing, settings.spacing_per_weight * field.min_weight()));
}

double lattice_cell(const SkeletonField& field, const ExtractionSettings& settings) {
  const glm::dvec2 extent = field.upper_corner() - field.lower_corner();
  const double area_cell = std::sqrt(extent.x * extent.y / settings.max_lattice_nodes);
  return std::max({0.5 * field.min_weight(), area_cell, 0.25});
}

glm::dvec2 project_onto_contour(const SkeletonField& field, glm::dvec2 p, int steps, double max_step) {
  for (int i = 0; i < steps; ++i) {
    const FieldSample s = field.sample(p);
    const double g2 = glm::dot(s.gradient, s.gradient);
    if (g2 < 1e-18) break;
    glm::dvec2 move = -(s.value - iso_value) / g2 * s.gradient;
    const double length = glm::length(move);
    if (length > max_step) move *= max_step / length;
    p += move;
  }
  return p;
}

std::vector<ContourLoop> extract_contour(const SkeletonField& field, float& spacing, const ExtractionSettings& settings) {
  std::vector<ContourLoop> loops;
  spacing = static_cast<float>(sample_spacing(field, settings));
  if (field.empty()) return loops;
  const double cell = lattice_cell(field, settings);
  const double max_step = 0.5 * field.min_weight();
  for (std::vector<glm::dvec2>& coarse : march_squares(field, cell)) {
    for (glm::dvec2& p : coarse) p = project_onto_contour(field, p, newton_steps_before_resampling, max_step);
    std::vector<glm::dvec2> fine = resample_by_arc_length(coarse, spacing, settings.max_samples_per_loop);
    ContourLoop loop;
    loop.points.reserve(fine.size());
    for (const glm::dvec2& p : fine)
      loop.points.emplace_back(project_onto_contour(field, p, newton_steps_after_resampling, max_step));
    loop.hole = signed_area(loop.points) < 0.0;
    loops.push_back(std::move(loop));
  }
  return loops;
}

void track_contour(const SkeletonField& field, Contour& contour, const ExtractionSettings& settings) {
  if (field.empty()) {
    contour.loops.clear();
    return;
  }
  contour.spacing = static_cast<float>(sample_spacing(field, settings));
  const double max_step = 0.5 * field.min_weight();
  for (ContourLoop& loop : contour.loops) {
    std::vector<glm::dvec2> pulled;
    pulled.reserve(loop.points.size());
    for (const glm::vec2& p : loop.points)
      pulled.push_back(project_onto_contour(field, glm::dvec2(p), tracking_steps_before_resampling, max_step));
    const std::vector<glm::dvec2> fine = resample_by_arc_length(pulled, contour.spacing, settings.max_samples_per_loop);
    loop.points.clear();
    for (const glm::dvec2& p : fine)
      loop.points.emplace_back(project_onto_contour(field, p, tracking_steps_after_resampling, max_step));
  }
}

std::vector<glm::dvec2> resample_open_run(const std::vector<glm::dvec2>& run, double spacing) {
  if (run.size() < 2 || !(spacing > 0.0)) return run;
  std::vector<double> cumulative(run.size(), 0.0);
  for (std::size_t i = 1; i < run.size(); ++i) cumulative[i] = cumulative[i - 1] + glm::length(run[i] - run[i - 1]);
  const double length = cumulative.back();
  // A run whose samples are still within half to twice the spacing keeps its count: resampled every
  // tick, a contour would otherwise gain or lose a sample per run each time by rounding.
  const double wanted = length / spacing;
  const auto had = static_cast<double>(run.size() - 1);
  const auto pieces = wanted >= 0.5 * had && wanted <= 2.0 * had
                          ? run.size() - 1
                          : std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(wanted + 0.5)));
  std::vector<glm::dvec2> out;
  out.reserve(pieces + 1);
  std::size_t segment = 0;
  for (std::size_t k = 0; k < pieces; ++k) {
    const double s = length * static_cast<double>(k) / static_cast<double>(pieces);
    while (segment + 2 < run.size() && cumulative[segment + 1] < s) ++segment;
    const double piece = cumulative[segment + 1] - cumulative[segment];
    const double t = piece > 0.0 ? (s - cumulative[segment]) / piece : 0.0;
    out.push_back(run[segment] + t * (run[segment + 1] - run[segment]));
  }
  out.push_back(run.back());
  return out;
}

double signed_area(const std::vector<glm::vec2>& loop) {
  double twice = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const glm::dvec2 a(loop[i]);
    const glm::dvec2 b(loop[(i + 1) % loop.size()]);
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice;
}

}  // namespace sks::contour
