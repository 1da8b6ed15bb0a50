#include "systems/render/label_placement.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace sks::render {
namespace {

bool overlap(glm::vec2 a, glm::vec2 b, glm::vec2 size) {
  return a.x < b.x + size.x && b.x < a.x + size.x && a.y < b.y + size.y && b.y < a.y + size.y;
}

TEST(LabelPlacement, ALabelTakesItsOwnPlaceWhenItIsFree) {
  LabelPlacer labels;
  EXPECT_EQ(labels.place({10, 10}, {20, 12}, {5, 5}), glm::vec2(10, 10));
  EXPECT_EQ(labels.place({100, 10}, {20, 12}, {95, 5}), glm::vec2(100, 10));
}

// Where five edges meet, their five labels would all want the same place: none overlaps another.
TEST(LabelPlacement, LabelsCrowdingAJoinNeverOverlap) {
  LabelPlacer labels;
  std::vector<glm::vec2> placed;
  const glm::vec2 size{18, 12};
  for (int i = 0; i < 12; ++i)
    if (const auto at = labels.place({300.0f + 0.5f * static_cast<float>(i), 200.0f}, size, {296, 196})) placed.push_back(*at);
  EXPECT_GE(placed.size(), 8u) << "room is found around the join";
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (std::size_t j = i + 1; j < placed.size(); ++j) EXPECT_FALSE(overlap(placed[i], placed[j], size)) << i << " and " << j;
}

TEST(LabelPlacement, WhenNoPlaceIsLeftTheLabelIsLeftOut) {
  LabelPlacer labels;
  int placed = 0;
  for (int i = 0; i < 200; ++i) placed += labels.place({50, 50}, {30, 12}, {50, 50}).has_value() ? 1 : 0;
  EXPECT_LT(placed, 200);
  EXPECT_GT(placed, 10);
}

}  // namespace
}  // namespace sks::render
