#include "systems/recognition/gesture_set.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::recognition {
namespace {

using test::circle;
using test::polyline;

std::vector<LabelledStroke> labelled() {
  std::vector<LabelledStroke> out;
  for (std::uint64_t e = 1; e <= 3; ++e) {
    out.push_back({"up", "", "", polyline({{0, 100}, {0, 0}}, 10, 3.0, e)});
    out.push_back({"circle", "", "", circle(50, 50, 40, 0.0, true, 40, 3.0, e)});
    out.push_back({"v", "", "", polyline({{0, 0}, {50, 80}, {100, 0}}, 10, 3.0, e)});
  }
  return out;
}

TEST(GestureSet, ClassesInNameOrderWithTheirExamples) {
  const GestureSet set = train_gesture_set(labelled());
  EXPECT_EQ(set.class_names, (std::vector<std::string>{"circle", "up", "v"}));
  EXPECT_EQ(set.examples[1].size(), 3u);
}

TEST(GestureSet, JsonRoundTripClassifiesTheSameBits) {
  const GestureSet set = train_gesture_set(labelled());
  const GestureSet back = parse_gesture_set(gesture_set_to_json(set), "set.json");
  EXPECT_EQ(back.class_names, set.class_names);
  EXPECT_EQ(back.recognizer.fusion_weight, set.recognizer.fusion_weight);
  EXPECT_EQ(back.recognizer.rubine.precision.values, set.recognizer.rubine.precision.values);
  EXPECT_EQ(back.recognizer.templates.within_class_distance, set.recognizer.templates.within_class_distance);
  EXPECT_EQ(back.recognizer.templates.within_class_spread, set.recognizer.templates.within_class_spread);
  EXPECT_EQ(back.recognizer.templates.between_class_distance, set.recognizer.templates.between_class_distance);
  const StrokePoints s = polyline({{0, 0}, {45, 70}, {90, 5}}, 12, 2.0, 99);
  for (const RecognizerKind kind : {RecognizerKind::rubine, RecognizerKind::templates, RecognizerKind::combined}) {
    const Recognition a = recognize(set.recognizer, s, kind);
    const Recognition b = recognize(back.recognizer, s, kind);
    EXPECT_EQ(a.best, b.best);
    EXPECT_EQ(a.score, b.score);
    EXPECT_EQ(a.accepted, b.accepted);
  }
  EXPECT_EQ(gesture_set_to_json(back), gesture_set_to_json(set));
}

TEST(GestureSet, ASetWithoutTrainedPartIsTrainedWhenOpened) {
  const GestureSet set = parse_gesture_set(
      R"({"format":"sketchstage-gestures","version":1,"classes":[
          {"name":"right","examples":[[[0,0,0],[50,0,50],[100,0,100]]]},
          {"name":"down","examples":[[[0,0,0],[0,50,50],[0,100,100]]]}]})",
      "hand.json");
  EXPECT_EQ(recognize(set.recognizer, {{10, 10, 0}, {10, 60, 40}, {12, 120, 80}}, RecognizerKind::combined).best, 1u);
}

void expect_error(const std::string& text, const std::string& message) {
  try {
    parse_gesture_set(text, "g.json");
    FAIL() << "no error for " << text;
  } catch (const GestureFileError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(GestureSet, ErrorsNameTheFileAndThePlace) {
  expect_error("{", "g.json: byte 2: not valid JSON");
  expect_error(R"({"format":"x","version":1,"classes":[]})", "g.json: /format: expected \"sketchstage-gestures\"");
  expect_error(R"({"format":"sketchstage-gestures","version":3,"classes":[]})",
               "g.json: /version: unsupported version (this program reads 1 to 2)");
  expect_error(R"({"format":"sketchstage-gestures","version":1,"classes":[{"name":"a","examples":[[[0,0]]]}]})",
               "g.json: /classes/0/examples/0/0: expected 3 to 3 entries");
  expect_error(R"({"format":"sketchstage-gestures","version":1,"classes":[{"name":"a","examples":[[[0,0,0]]]},{"name":"a","examples":[[[0,0,0]]]}]})",
               "g.json: /classes/1/name: a second class named a");
  const std::string good = gesture_set_to_json(train_gesture_set(labelled()));
  std::string broken = good;
  broken.replace(broken.find("\"fusion_weight\":"), 16, "\"fusion_weigh\":");
  expect_error(broken, "g.json: /trained/fusion_weight: missing");
  std::string no_steps = good;
  no_steps.replace(no_steps.find("\"steps\":"), 8, "\"stops\":");
  expect_error(no_steps, "g.json: /trained/templates/classes/0/steps: missing");
}

TEST(GestureSet, ExamplesWithGeneratedTimesMakeASetThatLearnsNoTimeAndSaysSo) {
  std::vector<LabelledStroke> strokes = labelled();
  EXPECT_TRUE(train_gesture_set(strokes).recognizer.examples_timed);
  strokes[4].generated_timing = true;
  const GestureSet set = train_gesture_set(strokes);
  EXPECT_FALSE(set.recognizer.examples_timed) << "one made-up time is enough to trust none";
  const std::string text = gesture_set_to_json(set);
  EXPECT_NE(text.find("\"example_timing\":\"generated\""), std::string::npos);
  const GestureSet back = parse_gesture_set(text, "set.json");
  EXPECT_FALSE(back.recognizer.examples_timed);
  EXPECT_EQ(back.recognizer.rubine_without_time.precision.values, set.recognizer.rubine_without_time.precision.values);
  EXPECT_EQ(gesture_set_to_json(train_gesture_set(labelled())).find("example_timing"), std::string::npos)
      << "a recorded set's file is as before";
  std::string bad = text;
  bad.replace(bad.find("\"generated\""), 11, "\"guessed\"");
  expect_error(bad, "g.json: /example_timing: expected \"recorded\" or \"generated\"");
}

// A version 1 set has no warping steps in its trained part: it is trained again from its examples
// and then classifies as a set trained now.
TEST(GestureSet, AVersionOneSetIsTrainedAgainFromItsExamples) {
  const GestureSet set = train_gesture_set(labelled());
  std::string old = gesture_set_to_json(set);
  old.replace(old.find("\"version\":2"), 11, "\"version\":1");
  old.replace(old.find("\"steps\":"), 8, "\"stops\":");
  const GestureSet opened = parse_gesture_set(old, "old.json");
  EXPECT_EQ(gesture_set_to_json(opened), gesture_set_to_json(set));
}

TEST(GestureSet, SavesAndOpens) {
  const auto path = std::filesystem::temp_directory_path() / "sketchstage_gesture_set_test.json";
  const GestureSet set = train_gesture_set(labelled());
  save_gesture_set(set, path.string());
  EXPECT_EQ(open_gesture_set(path.string()).class_names, set.class_names);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sks::recognition
