#pragma once
// Training a gesture set from strokes drawn in the app: the user is asked for each class in turn,
// `per_class` strokes each, and the visible finished ink strokes of the session, in the order they
// were drawn, are that plan's examples. Undo takes a stroke back and asks for it again, so the
// labels follow from the World alone: a recorded session (journal or script) gives the same set
// when trained again later.

#include <cstddef>
#include <string>
#include <vector>

#include "engine/ecs/world.hpp"
#include "systems/recognition/labelled_strokes.hpp"

namespace sks::game {

struct GestureDrawingPlan {
  std::vector<std::string> classes;
  std::size_t per_class = 5;

  std::size_t total() const { return classes.size() * per_class; }
};

// "up,down,left" and a count. Throws std::runtime_error for no class, an empty or repeated name,
// or a count of 0.
GestureDrawingPlan make_gesture_drawing_plan(const std::string& class_list, std::size_t per_class);

// How many strokes drawn_strokes would give.
std::size_t count_drawn_strokes(const ecs::World& world);
// The visible finished ink strokes, in drawing order, as the recognizer takes them.
std::vector<recognition::StrokePoints> drawn_strokes(const ecs::World& world);

// The first plan.total() strokes labelled by the plan; strokes beyond it are left out.
std::vector<recognition::LabelledStroke> label_drawn_strokes(const GestureDrawingPlan& plan,
                                                             const std::vector<recognition::StrokePoints>& strokes);

// What to ask for next, after `drawn` strokes: "draw 'up' (2 of 5)", or that all are drawn.
std::string drawing_prompt(const GestureDrawingPlan& plan, std::size_t drawn);

}  // namespace sks::game
