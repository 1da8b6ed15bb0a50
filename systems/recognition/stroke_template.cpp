#include "systems/recognition/stroke_template.hpp"

#include <cmath>

namespace sks::recognition {

namespace {

// Not std::hypot: its last bit differs between libms; sqrt is exact everywhere.
double distance(double x0, double y0, double x1, double y1) { return std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0)); }

}  // namespace

StrokePoints resample(const StrokePoints& points, std::size_t n) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += distance(points[i - 1].x, points[i - 1].y, points[i].x, points[i].y);
  StrokePoints out;
  if (points.empty() || n == 0) return out;
  out.reserve(n);
  out.push_back(points.front());
  if (n == 1) return out;
  if (length <= 0.0) {
    while (out.size() < n) out.push_back(points.front());
    return out;
  }
  const double step = length / static_cast<double>(n - 1);
  double carried = 0.0;  // path length since the last emitted point
  StrokePoint previous = points.front();
  for (std::size_t i = 1; i < points.size() && out.size() < n; ++i) {
    StrokePoint current = points[i];
    double segment = distance(previous.x, previous.y, current.x, current.y);
    while (carried + segment >= step && out.size() < n) {
      const double u = (step - carried) / segment;
      StrokePoint q{previous.x + u * (current.x - previous.x), previous.y + u * (current.y - previous.y),
                    previous.t_ms + u * (current.t_ms - previous.t_ms)};
      out.push_back(q);
      previous = q;
      segment = distance(previous.x, previous.y, current.x, current.y);
      carried = 0.0;
    }
    carried += segment;
    previous = current;
  }
  // Rounding can leave the last point unemitted.
  while (out.size() < n) out.push_back(points.back());
  return out;
}

namespace {

TemplateVector positions_of(const StrokePoints& r) { return centred_unit_vector<template_points>(r); }

// The unit direction of each step between consecutive points; returns how many are nonzero.
template <std::size_t Size>
std::size_t unit_steps(const StrokePoints& r, std::array<double, Size>& v) {
  std::size_t nonzero = 0;
  for (std::size_t i = 0; 2 * i < Size && i + 1 < r.size(); ++i) {
    const double dx = r[i + 1].x - r[i].x;
    const double dy = r[i + 1].y - r[i].y;
    const double length = std::sqrt(dx * dx + dy * dy);
    if (length <= 0.0) continue;
    v[2 * i] = dx / length;
    v[2 * i + 1] = dy / length;
    ++nonzero;
  }
  return nonzero;
}

}  // namespace

TemplateVector make_template_vector(const StrokePoints& points) {
  if (points.empty()) return {};
  return positions_of(resample(points, template_points));
}

StepVector make_step_vector(const StrokePoints& points) {
  StepVector v{};
  if (!points.empty()) unit_steps(resample(points, template_points), v);
  return v;
}

StrokeShape make_stroke_shape(const StrokePoints& points) {
  if (points.empty()) return {};
  return shape_of_resampled(resample(points, template_points));
}

StrokeShape shape_of_resampled(const StrokePoints& resampled) {
  if (resampled.size() != template_points) return {};
  StrokeShape shape{positions_of(resampled), {}, {}};
  const std::size_t nonzero = unit_steps(resampled, shape.steps);
  // The template's directions are the same steps scaled to unit length as a whole.
  const double scale = nonzero > 0 ? 1.0 / std::sqrt(static_cast<double>(nonzero)) : 0.0;
  for (std::size_t i = 0; i < shape.steps.size(); ++i) shape.directions[i] = shape.steps[i] * scale;
  return shape;
}

double similarity_any_rotation(const RotationFit& fit) { return std::sqrt(fit.a * fit.a + fit.b * fit.b); }

bool best_rotation_beyond_45_degrees(const RotationFit& fit) { return !(fit.a > 0.0 && std::fabs(fit.b) <= fit.a); }

double similarity_within_45_degrees(const RotationFit& fit) {
  if (!best_rotation_beyond_45_degrees(fit)) return similarity_any_rotation(fit);
  // The similarity a cos t + b sin t is unimodal in t, so the best allowed rotation is the bound
  // nearer to the optimum.
  const double half = std::sqrt(0.5);
  return half * (fit.a + std::fabs(fit.b));
}

}  // namespace sks::recognition
