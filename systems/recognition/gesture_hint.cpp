#include "systems/recognition/gesture_hint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sks::recognition {

StrokePoints stroke_prefix(const StrokePoints& points, double fraction) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double dx = points[i].x - points[i - 1].x, dy = points[i].y - points[i - 1].y;
    length += std::sqrt(dx * dx + dy * dy);
  }
  StrokePoints out;
  if (points.empty()) return out;
  out.push_back(points.front());
  const double wanted = fraction * length;
  double walked = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double dx = points[i].x - points[i - 1].x, dy = points[i].y - points[i - 1].y;
    const double step = std::sqrt(dx * dx + dy * dy);
    if (walked + step >= wanted) {
      const double u = step > 0.0 ? (wanted - walked) / step : 0.0;
      out.push_back({points[i - 1].x + u * dx, points[i - 1].y + u * dy, points[i - 1].t_ms + u * (points[i].t_ms - points[i - 1].t_ms)});
      return out;
    }
    walked += step;
    out.push_back(points[i]);
  }
  return out;
}

namespace {

// Every cut from one fine resampling: its points are equally spaced along the path, so a prefix
// resampled is an interpolation by index, without walking the stroke again for each cut.
std::array<StrokeShape, hint_fractions.size()> prefix_shapes(const StrokePoints& stroke) {
  constexpr std::size_t fine = 8 * (template_points - 1) + 1;
  const StrokePoints r = resample(stroke, fine);
  std::array<StrokeShape, hint_fractions.size()> shapes{};
  if (r.size() != fine) return shapes;
  StrokePoints cut(template_points);
  for (std::size_t f = 0; f < hint_fractions.size(); ++f) {
    for (std::size_t j = 0; j < template_points; ++j) {
      const double at = hint_fractions[f] * static_cast<double>(fine - 1) * static_cast<double>(j) / static_cast<double>(template_points - 1);
      const std::size_t i = std::min(static_cast<std::size_t>(at), fine - 2);
      const double u = at - static_cast<double>(i);
      cut[j] = {r[i].x + u * (r[i + 1].x - r[i].x), r[i].y + u * (r[i + 1].y - r[i].y), r[i].t_ms + u * (r[i + 1].t_ms - r[i].t_ms)};
    }
    shapes[f] = shape_of_resampled(cut);
  }
  return shapes;
}

}  // namespace

PrefixModel train_prefixes(const std::vector<std::vector<StrokePoints>>& examples, const TemplateModel& templates) {
  PrefixModel model;
  model.prefixes.reserve(examples.size());
  for (std::size_t c = 0; c < examples.size(); ++c) {
    auto& list = model.prefixes.emplace_back();
    list.reserve(examples[c].size());
    for (const StrokePoints& s : examples[c]) list.push_back(prefix_shapes(s));
    model.rotation_invariant.push_back(c < templates.classes.size() && templates.classes[c].rotation_invariant);
  }
  return model;
}

GestureHint hint_for_partial_stroke(const PrefixModel& model, const StrokePoints& partial) {
  GestureHint hint;
  if (model.prefixes.empty() || partial.size() < 2) return hint;
  const StrokeShape shape = make_stroke_shape(partial);
  double best = std::numeric_limits<double>::infinity(), second = best;
  for (std::size_t c = 0; c < model.prefixes.size(); ++c) {
    double class_best = std::numeric_limits<double>::infinity();
    double class_drawn = 0.0;
    for (const auto& cuts : model.prefixes[c])
      for (std::size_t f = 0; f < hint_fractions.size(); ++f) {
        const double d = shape_distance(cuts[f], shape, model.rotation_invariant[c]);
        if (d < class_best) {
          class_best = d;
          class_drawn = hint_fractions[f];
        }
      }
    if (class_best < best) {
      second = best;
      best = class_best;
      hint.best = c;
      hint.drawn = class_drawn;
    } else if (class_best < second) {
      second = class_best;
    }
  }
  hint.confidence = std::isfinite(second) && second > 0.0 ? 1.0 - best / second : 0.0;
  hint.available = std::isfinite(second) && hint.drawn >= hint_from_fraction;
  return hint;
}

}  // namespace sks::recognition
