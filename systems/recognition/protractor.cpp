#include "systems/recognition/protractor.hpp"

#include <cmath>

#include "systems/recognition/stroke_template.hpp"

namespace sks::recognition {

ProtractorVector make_protractor_vector(const StrokePoints& points) {
  ProtractorVector v{};
  const StrokePoints r = resample(points, protractor_points);
  if (r.size() != protractor_points) return v;
  double cx = 0.0, cy = 0.0;
  for (const StrokePoint& p : r) {
    cx += p.x;
    cy += p.y;
  }
  cx /= static_cast<double>(protractor_points);
  cy /= static_cast<double>(protractor_points);
  double norm = 0.0;
  for (std::size_t i = 0; i < protractor_points; ++i) {
    v[2 * i] = r[i].x - cx;
    v[2 * i + 1] = r[i].y - cy;
    norm += v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1];
  }
  norm = std::sqrt(norm);
  if (norm > 0.0)
    for (double& x : v) x /= norm;
  return v;
}

ProtractorModel train_protractor(const std::vector<std::vector<StrokePoints>>& examples) {
  ProtractorModel model;
  for (const auto& list : examples) {
    auto& out = model.classes.emplace_back();
    for (const StrokePoints& s : list) out.push_back(make_protractor_vector(s));
  }
  return model;
}

ProtractorResult classify_protractor(const ProtractorModel& model, const StrokePoints& points) {
  const ProtractorVector v = make_protractor_vector(points);
  ProtractorResult result;
  for (std::size_t c = 0; c < model.classes.size(); ++c)
    for (const ProtractorVector& t : model.classes[c]) {
      const double s = similarity_any_rotation(rotation_fit(t, v));
      if (s > result.similarity) {
        result.similarity = s;
        result.best = c;
      }
    }
  return result;
}

}  // namespace sks::recognition
