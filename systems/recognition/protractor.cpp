#include "systems/recognition/protractor.hpp"

#include <cmath>

#include "systems/recognition/stroke_template.hpp"

namespace sks::recognition {

ProtractorVector make_protractor_vector(const StrokePoints& points) {
  return centred_unit_vector<protractor_points>(resample(points, protractor_points));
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
