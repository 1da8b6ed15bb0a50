#include "game/gesture_drawing.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

#include "components/stroke.hpp"
#include "systems/recognition/gesture_recognition_system.hpp"

namespace sks::game {

GestureDrawingPlan make_gesture_drawing_plan(const std::string& class_list, std::size_t per_class) {
  GestureDrawingPlan plan;
  plan.per_class = per_class;
  if (per_class == 0) throw std::runtime_error("--per-class: at least one example of each gesture is needed");
  std::set<std::string> seen;
  std::size_t start = 0;
  while (start <= class_list.size()) {
    const std::size_t comma = std::min(class_list.find(',', start), class_list.size());
    const std::string name = class_list.substr(start, comma - start);
    if (name.empty()) throw std::runtime_error("--classes: an empty gesture name in '" + class_list + "'");
    if (!seen.insert(name).second) throw std::runtime_error("--classes: '" + name + "' named twice");
    plan.classes.push_back(name);
    start = comma + 1;
  }
  return plan;
}

namespace {

// The drawn examples in drawing order (sequence, then entity: the same order on every run).
std::vector<const Stroke*> drawn_examples(const ecs::World& world) {
  const ecs::Pool<Stroke>* pool = world.find_pool<Stroke>();
  if (pool == nullptr) return {};
  std::vector<std::pair<std::pair<std::uint32_t, ecs::Entity>, const Stroke*>> ordered;
  const std::vector<ecs::Entity>& owners = pool->entities();
  for (std::uint32_t pos = 0; pos < owners.size(); ++pos) {
    const Stroke& s = pool->read_at(pos);
    if (s.finished && !s.hidden && s.kind == StrokeKind::ink && !s.points.empty()) ordered.push_back({{s.sequence, owners[pos]}, &s});
  }
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const Stroke*> strokes;
  for (const auto& entry : ordered) strokes.push_back(entry.second);
  return strokes;
}

}  // namespace

std::size_t count_drawn_strokes(const ecs::World& world) { return drawn_examples(world).size(); }

std::vector<recognition::StrokePoints> drawn_strokes(const ecs::World& world) {
  std::vector<recognition::StrokePoints> strokes;
  for (const Stroke* s : drawn_examples(world)) strokes.push_back(systems::recognition_points(*s));
  return strokes;
}

std::vector<recognition::LabelledStroke> label_drawn_strokes(const GestureDrawingPlan& plan,
                                                             const std::vector<recognition::StrokePoints>& strokes) {
  std::vector<recognition::LabelledStroke> labelled;
  for (std::size_t i = 0; i < strokes.size() && i < plan.total(); ++i)
    labelled.push_back({plan.classes[i / plan.per_class], "", "", strokes[i]});
  return labelled;
}

std::string drawing_prompt(const GestureDrawingPlan& plan, std::size_t drawn) {
  if (drawn >= plan.total())
    return "all " + std::to_string(plan.total()) + " gestures drawn: close the window to save (Ctrl+Z takes the last back)";
  return "draw '" + plan.classes[drawn / plan.per_class] + "' (" + std::to_string(drawn % plan.per_class + 1) + " of " +
         std::to_string(plan.per_class) + ")";
}

}  // namespace sks::game
