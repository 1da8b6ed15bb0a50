#include "systems/recognition/gesture_classifier.hpp"

#include <gtest/gtest.h>

namespace sks::recognition {
namespace {

const char* two_classes =
    R"({"format":"sketchstage-gestures","version":1,"classes":[
        {"name":"right","examples":[[[0,0,0],[50,0,50],[100,0,100]]]},
        {"name":"down","examples":[[[0,0,0],[0,50,50],[0,100,100]]]}]})";

TEST(GestureClassifier, ParsesOnceAndAgainWhenTheTextChanges) {
  GestureClassifier c;
  c.set_json = two_classes;
  const GestureSet* first = &active_gesture_set(c);
  EXPECT_EQ(first->class_names.size(), 2u);
  EXPECT_EQ(&active_gesture_set(c), first);
  std::string renamed = two_classes;
  renamed.replace(renamed.find("right"), 5, "along");
  c.set_json = renamed;
  EXPECT_EQ(active_gesture_set(c).class_names[0], "along");
}

TEST(GestureClassifier, ABadSetIsReported) {
  GestureClassifier c;
  c.set_json = "{";
  EXPECT_THROW(active_gesture_set(c), GestureFileError);
}

}  // namespace
}  // namespace sks::recognition
