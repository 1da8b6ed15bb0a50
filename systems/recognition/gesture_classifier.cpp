#include "systems/recognition/gesture_classifier.hpp"

namespace sks::recognition {

const GestureSet& active_gesture_set(GestureClassifier& classifier) {
  // Only called with a stroke to classify, so the comparison costs nothing on other ticks.
  if (!classifier.parsed || classifier.parsed->source != classifier.set_json) {
    auto fresh = std::make_shared<ParsedGestureSet>();
    fresh->source = classifier.set_json;
    fresh->set = parse_gesture_set(classifier.set_json, "gesture set");
    classifier.parsed = std::move(fresh);
  }
  return classifier.parsed->set;
}

}  // namespace sks::recognition
