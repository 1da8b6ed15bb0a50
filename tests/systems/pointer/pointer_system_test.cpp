#include "systems/pointer/pointer_system.hpp"

#include <gtest/gtest.h>

#include "engine/input/pen_phase.hpp"
#include "tests/systems/system_test_support.hpp"

namespace sks::systems {
namespace {

TEST(PointerSystem, FollowsThePenWithPressureTiltAndButtons) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, "at 0 pen hover 10 20 barrel\n");
  const PointerState* p = sim.world().read_singleton<PointerState>();
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(p->in_range);
  EXPECT_FALSE(p->tip_down);
  EXPECT_TRUE(p->pen_flags & input::pen_flag::barrel);
  test::run_script(sim, "at 1 pen down 30.5 40 pressure 0.5 tilt 20 -10\n");
  p = sim.world().read_singleton<PointerState>();
  EXPECT_TRUE(p->tip_down);
  EXPECT_TRUE(p->from_pen);
  EXPECT_FLOAT_EQ(p->position.x, 30.5f);
  EXPECT_NEAR(p->pressure, 0.5f, 1e-4f);
  EXPECT_FLOAT_EQ(p->tilt.x, 20.0f);
  EXPECT_FLOAT_EQ(p->tilt.y, -10.0f);
  test::run_script(sim, "at 2 pen leave\n");
  EXPECT_FALSE(sim.world().read_singleton<PointerState>()->in_range);
}

TEST(PointerSystem, AMouseDragHasTheMousePressure) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, "at 0 mouse down 5 5 left\nat 1 mouse move 9 9\n");
  const PointerState* p = sim.world().read_singleton<PointerState>();
  EXPECT_TRUE(p->tip_down);
  EXPECT_FALSE(p->from_pen);
  EXPECT_FLOAT_EQ(p->pressure, input::mouse_pressure);
  test::run_script(sim, "at 2 mouse up 9 9 left\n");
  EXPECT_FALSE(sim.world().read_singleton<PointerState>()->tip_down);
}

TEST(PointerSystem, HeldKeysAreTrackedAndReleasedOnBlur) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, "at 0 key down B\nat 0 key down A ctrl\n");
  const KeyboardState* k = sim.world().read_singleton<KeyboardState>();
  ASSERT_EQ(k->held.size(), 2u);
  EXPECT_EQ(k->held[0], 'A') << "kept sorted";
  EXPECT_EQ(k->mods, input::key_mod::ctrl);
  test::run_script(sim, "at 1 window blur\n");
  EXPECT_TRUE(sim.world().read_singleton<KeyboardState>()->held.empty());
}

}  // namespace
}  // namespace sks::systems
