#pragma once
// The recognized gesture of a finished stroke, on the Stroke's entity: which class of the active
// gesture set it is, how sure the recognizer is, and whether it was accepted as a command; and the
// hint while it is drawn.

#include <cstdint>
#include <string>
#include <tuple>

#include "components/component_ids.hpp"

namespace sks {

struct Gesture {
  static constexpr std::uint16_t component_id = component_ids::gesture;
  static constexpr const char* component_name = "Gesture";

  std::string name;               // the class's name in the gesture set
  std::uint32_t class_index = 0;  // its place in the set
  double score = 0.0;             // the combined recognizer's fused distance: smaller is surer
  bool accepted = false;          // false: not a gesture of the set (rejected)

  static constexpr auto fields() {
    return std::make_tuple(&Gesture::name, &Gesture::class_index, &Gesture::score, &Gesture::accepted);
  }
};

// While a stroke is drawn, on its entity: the gesture it is likely becoming (the seed thesis'
// intelli-sense), for the display. Removed when the stroke is finished and gets its Gesture.
struct DrawingHint {
  static constexpr std::uint16_t component_id = component_ids::drawing_hint;
  static constexpr const char* component_name = "DrawingHint";

  std::string name;
  std::uint32_t class_index = 0;
  double drawn = 0.0;       // estimated share of the gesture drawn, 0.2 to 1
  double confidence = 0.0;  // 0 to 1
  bool available = false;   // from an estimated 40% of the gesture on

  static constexpr auto fields() {
    return std::make_tuple(&DrawingHint::name, &DrawingHint::class_index, &DrawingHint::drawn, &DrawingHint::confidence,
                           &DrawingHint::available);
  }
};

}  // namespace sks
