#pragma once
// A gesture set (DESIGN.md, "gesture set"): named classes with their training strokes and the
// trained recognizer, as JSON:
//   {"format": "sketchstage-gestures", "version": 2,
//    "classes": [{"name": "arrow", "examples": [[[x, y, t_ms], ...], ...]}, ...],
//    "trained": {"rubine": {"means", "counts", "precision", "degrees_of_freedom"},
//                "templates": {"within_class_distance", "within_class_spread", "between_class_distance",
//                              "within_class_warping", "between_class_warping",
//                              "classes": [{"rotation_invariant", "positions", "directions", "steps"}]},
//                "fusion_weight"},
//    "example_timing": "generated"}   (only for examples whose times a program made up)
// The trained part is stored so that a set classifies the same on every machine without
// retraining; a set without it, or of version 1 (before the warping steps), is trained from its
// examples when opened.

#include <string>
#include <string_view>
#include <vector>

#include "systems/recognition/gesture_hint.hpp"
#include "systems/recognition/gesture_recognizer.hpp"
#include "systems/recognition/labelled_strokes.hpp"

namespace sks::recognition {

struct GestureSet {
  std::vector<std::string> class_names;
  std::vector<std::vector<StrokePoints>> examples;  // per class
  GestureRecognizer recognizer;
  PrefixModel hints;  // the templates cut short, for hints while drawing; derived from the examples
};

// Classes in name order of the labelled strokes. Throws GestureFileError when there are none.
GestureSet train_gesture_set(const std::vector<LabelledStroke>& strokes);

std::string gesture_set_to_json(const GestureSet& set);
// Throws GestureFileError "NAME: /json/pointer: what" for the first fault.
GestureSet parse_gesture_set(std::string_view json_text, const std::string& name);

GestureSet open_gesture_set(const std::string& path);
void save_gesture_set(const GestureSet& set, const std::string& path);

}  // namespace sks::recognition
