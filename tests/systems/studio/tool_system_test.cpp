#include "systems/studio/tool_system.hpp"

#include <gtest/gtest.h>

#include "components/pointer.hpp"
#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "components/tool.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::systems {
namespace {

class ToolSystem : public ::testing::Test {
 protected:
  void SetUp() override {
    world_.register_component<PointerState>();
    world_.register_component<Skeleton>();
    world_.register_component<StructuringGesture>();
    world_.register_component<Tool>();
    world_.singleton<Skeleton>() = contour::initial_skeleton();
    world_.singleton<StructuringGesture>();
  }

  const Tool& hover_pen(glm::vec2 at, bool in_range = true) {
    PointerState& p = world_.singleton<PointerState>();
    p.position = at;
    p.from_pen = true;
    p.in_range = in_range;
    update_tool(world_);
    return *world_.read_singleton<Tool>();
  }

  ecs::World world_;
};

TEST_F(ToolSystem, HoveringShowsWhatAStrokeWouldStart) {
  const Tool inside = hover_pen({640, 320});
  EXPECT_EQ(inside.op(), StrokeOperator::structuring);
  EXPECT_NEAR(inside.radius, 50.0f, 1.0f) << "the weight a branch would start with";
  EXPECT_FALSE(inside.drawing);
  const Tool on_contour = hover_pen({640, 268});
  EXPECT_EQ(on_contour.op(), StrokeOperator::posturing);
  EXPECT_NEAR(on_contour.position.y, 270.0f, 0.2f) << "magnetic attraction to the contour";
  EXPECT_EQ(hover_pen({640, 200}).op(), StrokeOperator::removal);
  EXPECT_EQ(hover_pen({640, 320}, false).op(), StrokeOperator::none) << "a pen out of range shows no tool";
}

TEST_F(ToolSystem, WhileAStrokeGoesOnTheToolIsTheBranchsTip) {
  StructuringGesture& g = world_.singleton<StructuringGesture>();
  g.active = true;
  g.branch.tip = {{650, 150}, 33.0f};
  const Tool& tool = hover_pen({700, 100});
  EXPECT_TRUE(tool.drawing);
  EXPECT_EQ(tool.position, glm::vec2(650, 150)) << "the guided tip, not the pen";
  EXPECT_EQ(tool.radius, 33.0f);
}

}  // namespace
}  // namespace sks::systems
