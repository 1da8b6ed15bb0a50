#include "engine/ecs/take_all.hpp"

#include <gtest/gtest.h>

#include <tuple>

namespace sks::ecs {
namespace {

struct Asked {
  static constexpr std::uint16_t component_id = 200;
  static constexpr const char* component_name = "Asked";
  int value = 0;
  static constexpr auto fields() { return std::make_tuple(&Asked::value); }
};

TEST(TakeAll, TakesEveryValueInPoolOrderAndLeavesNone) {
  World world;
  const Entity a = world.create(), b = world.create();
  world.emplace<Asked>(b, Asked{2});
  world.emplace<Asked>(a, Asked{1});
  const auto taken = take_all<Asked>(world);
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[0].first, b);
  EXPECT_EQ(taken[0].second.value, 2);
  EXPECT_EQ(taken[1].first, a);
  EXPECT_TRUE(world.find_pool<Asked>()->empty());
  EXPECT_TRUE(world.alive(a) && world.alive(b)) << "the askers stay";
  EXPECT_TRUE(take_all<Asked>(world).empty());
}

TEST(TakeAll, NothingAskedIsNothingTaken) {
  World world;
  EXPECT_TRUE(take_all<Asked>(world).empty());
}

}  // namespace
}  // namespace sks::ecs
