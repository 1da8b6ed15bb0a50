#pragma once
// What several modes' simulations share, listed once: the pen's and keyboard's state, and the
// strokes the drawing and the presentation capture, and the studio's shape. Every pool a mode uses exists from tick 0, so
// each tick's hash has the same parts.

#include "components/contour.hpp"
#include "components/edit_history.hpp"
#include "components/pointer.hpp"
#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"
#include "components/skeleton_history.hpp"
#include "components/stroke.hpp"
#include "components/structuring_gesture.hpp"
#include "components/tool.hpp"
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

// The shape the contour studio's operators work on and what they keep while they work (studio,
// and the presentation's design mode).
inline void register_studio_components(ecs::World& world) {
  world.register_component<Skeleton>();
  world.register_component<Contour>();
  world.register_component<StructuringGesture>();
  world.register_component<SkeletonHistory>();
  world.register_component<Tool>();
  world.register_component<PosturingGesture>();
  world.register_component<GhostContour>();
}

}  // namespace sks::game
