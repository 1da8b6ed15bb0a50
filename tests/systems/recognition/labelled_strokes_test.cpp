#include "systems/recognition/labelled_strokes.hpp"

#include <gtest/gtest.h>

namespace sks::recognition {
namespace {

TEST(LabelledStrokes, ParsesTheDataFormat) {
  const auto s = parse_labelled_strokes(
      "{\"gesture\":\"arrow\",\"subject\":\"s02\",\"speed\":\"slow\",\"points\":[[1,2,0],[3,4,10]]}\n\n"
      "{\"gesture\":\"v\",\"points\":[[5,6,0]]}\n",
      "a.jsonl", true);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].gesture, "arrow");
  EXPECT_EQ(s[0].subject, "s02");
  EXPECT_EQ(s[0].speed, "slow");
  ASSERT_EQ(s[0].points.size(), 2u);
  EXPECT_EQ(s[0].points[1].x, 3.0);
  EXPECT_EQ(s[0].points[1].t_ms, 10.0);
  EXPECT_EQ(s[1].gesture, "v");
  EXPECT_TRUE(s[1].subject.empty());
  EXPECT_FALSE(s[0].generated_timing) << "times are a pen's unless a line says otherwise";
}

TEST(LabelledStrokes, ALineSaysWhenItsTimesWereMadeUp) {
  const auto s = parse_labelled_strokes("{\"gesture\":\"up\",\"timing\":\"generated\",\"points\":[[1,2,0]]}\n"
                                        "{\"gesture\":\"up\",\"timing\":\"recorded\",\"points\":[[1,2,0]]}\n",
                                        "a.jsonl", true);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].generated_timing);
  EXPECT_FALSE(s[1].generated_timing);
}

void expect_error(const std::string& text, const std::string& start, bool require_label = true) {
  try {
    parse_labelled_strokes(text, "f.jsonl", require_label);
    FAIL() << "no error for " << text;
  } catch (const GestureFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(start, 0), 0u) << e.what();
  }
}

TEST(LabelledStrokes, ErrorsNameTheFileAndLine) {
  const std::string good = "{\"gesture\":\"v\",\"points\":[[0,0,0]]}\n";
  expect_error(good + "{not json\n", "f.jsonl:2: not valid JSON");
  expect_error(good + good + "[1,2]\n", "f.jsonl:3: expected a JSON object");
  expect_error("{\"points\":[[0,0,0]]}\n", "f.jsonl:1: no \"gesture\"");
  expect_error("{\"gesture\":\"v\"}\n", "f.jsonl:1: no \"points\"");
  expect_error("{\"gesture\":\"v\",\"points\":[]}\n", "f.jsonl:1: \"points\" is empty");
  expect_error("{\"gesture\":\"v\",\"points\":[[0,0]]}\n", "f.jsonl:1: point 0: expected [x, y, t_ms]");
  expect_error("{\"gesture\":\"v\",\"points\":[[0,\"a\",0]]}\n", "f.jsonl:1: point 0: expected numbers");
  expect_error("{\"gesture\":\"v\",\"points\":[[0,0,5],[1,1,4]]}\n", "f.jsonl:1: point 1: time goes backwards");
  expect_error("{\"gesture\":3,\"points\":[[0,0,0]]}\n", "f.jsonl:1: \"gesture\" is not a string");
}

TEST(LabelledStrokes, AnUnknownTimingIsNamed) {
  expect_error("{\"gesture\":\"up\",\"timing\":\"roughly\",\"points\":[[1,2,0]]}", "f.jsonl:1: \"timing\" is \"roughly\"");
}

TEST(LabelledStrokes, StrokesToClassifyNeedNoLabel) {
  EXPECT_EQ(parse_labelled_strokes("{\"points\":[[0,0,0]]}", "s.jsonl", false).size(), 1u);
}

TEST(LabelledStrokes, AMissingFolderIsNamed) {
  EXPECT_THROW(gesture_files("/nonexistent/gestures"), GestureFileError);
}

}  // namespace
}  // namespace sks::recognition
