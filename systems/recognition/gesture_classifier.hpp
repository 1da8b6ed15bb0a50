#pragma once
// The World's active gesture set, a singleton. The set is held as its JSON text, which is what
// affects the future and what is hashed and snapshotted; the parsed recognizer is a cache built
// from that text on first use (shared, so snapshots copy it cheaply, and rebuilt when absent).

#include <cstdint>
#include <memory>
#include <string>
#include <tuple>

#include "components/component_ids.hpp"
#include "systems/recognition/gesture_set.hpp"

namespace sks::recognition {

// A parsed set and the text it came from, so that a changed text is noticed.
struct ParsedGestureSet {
  std::string source;
  GestureSet set;
};

struct GestureClassifier {
  static constexpr std::uint16_t component_id = component_ids::gesture_classifier;
  static constexpr const char* component_name = "GestureClassifier";

  std::string set_json;  // a gesture set (gesture_set.hpp); empty: no recognition
  std::shared_ptr<const ParsedGestureSet> parsed;  // from set_json; not a field: derived, never state

  static constexpr auto fields() { return std::make_tuple(&GestureClassifier::set_json); }
};

// The parsed set, built from the text when the cache is empty or stale. Throws GestureFileError
// for a bad set.
const GestureSet& active_gesture_set(GestureClassifier& classifier);

}  // namespace sks::recognition
