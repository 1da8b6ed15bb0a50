#pragma once
// Labelled gesture strokes in JSON lines, the format of ../shared/data/gestures: one object per
// line, {"gesture": NAME, "subject": S, "speed": V, "points": [[x, y, t_ms], ...]}; "subject" and
// "speed" are optional. Blank lines are skipped. `"timing": "generated"` marks a stroke whose times
// a program made up (the default, "recorded", is a pen's), so that no recognizer learns them.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "systems/recognition/stroke_points.hpp"

namespace sks::recognition {

class GestureFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LabelledStroke {
  std::string gesture;  // empty when the line has none (strokes to classify)
  std::string subject;
  std::string speed;
  StrokePoints points;
  bool generated_timing = false;
};

// Throws GestureFileError "NAME:LINE: what" for the first bad line. `require_label`: "gesture" must
// be present.
std::vector<LabelledStroke> parse_labelled_strokes(std::string_view text, const std::string& name, bool require_label);
std::vector<LabelledStroke> read_labelled_strokes(const std::string& path, bool require_label = true);

// Every .jsonl file of a folder in name order, or the file itself.
std::vector<std::string> gesture_files(const std::string& file_or_folder);

}  // namespace sks::recognition
