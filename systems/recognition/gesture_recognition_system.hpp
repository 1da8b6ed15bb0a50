#pragma once
// Gives each finished, visible ink stroke a Gesture component from the World's GestureClassifier
// (the combined recognizer), once; while an ink stroke is drawn, keeps its DrawingHint up to date. Without a classifier or with an empty set it does nothing, so a
// session without gestures keeps its hashes. Deterministic: double maths with sqrt and the portable
// atan2 and exp only, over the stroke's recorded positions and device times.

#include "engine/ecs/world.hpp"
#include "systems/recognition/stroke_points.hpp"

namespace sks {
struct Stroke;
}

namespace sks::systems {

void recognize_gestures(ecs::World& world);

// A Stroke's samples as the recognizer takes them: pixels, milliseconds since the first sample.
recognition::StrokePoints recognition_points(const Stroke& stroke);

}  // namespace sks::systems
