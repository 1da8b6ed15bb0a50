#include "systems/recognition/gesture_recognition_system.hpp"

#include <vector>

#include "components/gesture.hpp"
#include "components/stroke.hpp"
#include "systems/recognition/gesture_classifier.hpp"

namespace sks::systems {

recognition::StrokePoints recognition_points(const Stroke& stroke) {
  recognition::StrokePoints points;
  points.reserve(stroke.points.size());
  const std::uint64_t start = stroke.points.empty() ? 0 : stroke.points.front().time_us;
  for (const StrokePoint& p : stroke.points)
    points.push_back({static_cast<double>(p.position.x), static_cast<double>(p.position.y),
                      static_cast<double>(p.time_us - start) / 1000.0});
  return points;
}

void recognize_gestures(ecs::World& world) {
  const auto* present = world.read_singleton<recognition::GestureClassifier>();
  if (present == nullptr || present->set_json.empty()) return;
  std::vector<ecs::Entity> finished, drawing;
  world.view<const Stroke>().each([&](ecs::Entity e, const Stroke& stroke) {
    if (stroke.hidden || stroke.kind != StrokeKind::ink || stroke.points.empty() || world.has<Gesture>(e)) return;
    (stroke.finished ? finished : drawing).push_back(e);
  });
  if (finished.empty() && drawing.empty()) return;
  // Mutable only now: the parsed cache may have to be built, and the classifier is hashed again.
  const recognition::GestureSet& set = recognition::active_gesture_set(world.singleton<recognition::GestureClassifier>());
  for (const ecs::Entity e : finished) {
    const recognition::Recognition r =
        recognition::recognize(set.recognizer, recognition_points(world.read<Stroke>(e)), recognition::RecognizerKind::combined);
    Gesture g;
    g.name = set.class_names[r.best];
    g.class_index = static_cast<std::uint32_t>(r.best);
    g.score = r.score;
    g.accepted = r.accepted;
    world.emplace<Gesture>(e, std::move(g));
    world.remove<DrawingHint>(e);
  }
  for (const ecs::Entity e : drawing) {
    const recognition::GestureHint h = recognition::hint_for_partial_stroke(set.hints, recognition_points(world.read<Stroke>(e)));
    DrawingHint hint;
    hint.name = set.class_names[h.best];
    hint.class_index = static_cast<std::uint32_t>(h.best);
    hint.drawn = h.drawn;
    hint.confidence = h.confidence;
    hint.available = h.available;
    if (DrawingHint* current = world.find<DrawingHint>(e)) *current = std::move(hint);
    else world.emplace<DrawingHint>(e, std::move(hint));
  }
}

}  // namespace sks::systems
