#include "systems/render/finished_stroke_cache.hpp"

#include <gtest/gtest.h>

namespace sks::render {
namespace {

Stroke line_stroke(std::uint32_t sequence, float y) {
  Stroke s;
  s.sequence = sequence;
  s.finished = true;
  for (int i = 0; i < 5; ++i) s.points.push_back({{10.0f * static_cast<float>(i), y}, 0.7f, {0, 0}, 0});
  return s;
}

std::vector<ShapeVertex> fresh_vertices(const std::vector<const Stroke*>& strokes, float feather) {
  FinishedStrokeCache cache;
  cache.update(strokes, feather, 2.0f);
  return cache.vertices();
}

bool same(const std::vector<ShapeVertex>& a, const std::vector<ShapeVertex>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].position != b[i].position || a[i].start != b[i].start || a[i].end != b[i].end || a[i].radii != b[i].radii)
      return false;
  return true;
}

TEST(FinishedStrokeCache, OnlyNewlyFinishedStrokesAreTessellated) {
  const Stroke a = line_stroke(1, 10);
  const Stroke b = line_stroke(2, 50);
  const Stroke c = line_stroke(3, 90);
  FinishedStrokeCache cache;
  EXPECT_TRUE(cache.update(std::vector<const Stroke*>{&a, &b}, 1.0f, 2.0f));
  EXPECT_EQ(cache.tessellated_strokes(), 2u);
  EXPECT_FALSE(cache.update(std::vector<const Stroke*>{&a, &b}, 1.0f, 2.0f)) << "nothing new: nothing to upload";
  EXPECT_TRUE(cache.update(std::vector<const Stroke*>{&a, &b, &c}, 1.0f, 2.0f));
  EXPECT_EQ(cache.tessellated_strokes(), 3u) << "only the new stroke";
  EXPECT_TRUE(same(cache.vertices(), fresh_vertices({&a, &b, &c}, 1.0f)));
}

TEST(FinishedStrokeCache, AnythingElseRebuilds) {
  const Stroke a = line_stroke(1, 10);
  const Stroke b = line_stroke(2, 50);
  FinishedStrokeCache cache;
  cache.update(std::vector<const Stroke*>{&a, &b}, 1.0f, 2.0f);
  EXPECT_TRUE(cache.update(std::vector<const Stroke*>{&b}, 1.0f, 2.0f)) << "a was undone";
  EXPECT_TRUE(same(cache.vertices(), fresh_vertices({&b}, 1.0f)));
  EXPECT_TRUE(cache.update(std::vector<const Stroke*>{&b}, 2.0f, 2.0f)) << "another framebuffer scale";
  EXPECT_TRUE(same(cache.vertices(), fresh_vertices({&b}, 2.0f)));
  const Stroke other_b = line_stroke(2, 70);  // same sequence, other content: a restored snapshot
  EXPECT_TRUE(cache.update(std::vector<const Stroke*>{&other_b}, 2.0f, 2.0f));
  EXPECT_TRUE(same(cache.vertices(), fresh_vertices({&other_b}, 2.0f)));
  EXPECT_TRUE(cache.update(std::vector<const Stroke*>{}, 2.0f, 2.0f));
  EXPECT_TRUE(cache.vertices().empty());
}

}  // namespace
}  // namespace sks::render
