#pragma once
// What several modes' simulations share, listed once: the pen's and keyboard's state, and the
// strokes the drawing and the presentation capture. Every pool a mode uses exists from tick 0, so
// each tick's hash has the same parts.

#include "components/edit_history.hpp"
#include "components/pointer.hpp"
#include "components/stroke.hpp"
#include "engine/ecs/world.hpp"

namespace sks::game {

// PointerState and KeyboardState, which the `pointer` system keeps (every mode runs it first).
inline void register_pointer_components(ecs::World& world) {
  world.register_component<PointerState>();
  world.register_component<KeyboardState>();
}

// Stroke and StrokeCapture, which the `strokes` system writes (drawing, presentation).
inline void register_stroke_components(ecs::World& world) {
  world.register_component<Stroke>();
  world.register_component<StrokeCapture>();
}

}  // namespace sks::game
