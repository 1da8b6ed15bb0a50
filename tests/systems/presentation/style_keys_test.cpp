#include "systems/presentation/style_keys.hpp"

#include <string>

#include <gtest/gtest.h>

#include "components/presentation_style.hpp"
#include "engine/input/script.hpp"
#include "engine/sim/simulation.hpp"
#include "engine/sim/track_player.hpp"

namespace sks::systems {
namespace {

void press(Simulation& sim, const std::string& key) {
  const input::InputTrack track = input::parse_script("at " + std::to_string(sim.next_tick()) + " key " + key + "\n", "style keys");
  TrackPlayer player(sim, track);
  while (!player.finished()) player.step();
}

TEST(StyleKeys, VMovesTheStyleOnAndCtrlVDoesNot) {
  Simulation sim({{"style", cycle_style_by_keys}}, 0);
  sim.world().singleton<PresentationStyle>();
  press(sim, "V");
  EXPECT_EQ(sim.world().read_singleton<PresentationStyle>()->steps, 1u);
  EXPECT_EQ(shown_style(DrawingStyle::shaded, sim.world().read_singleton<PresentationStyle>()), DrawingStyle::outlined);
  press(sim, "V ctrl");
  press(sim, "W");
  EXPECT_EQ(sim.world().read_singleton<PresentationStyle>()->steps, 1u);
  press(sim, "V shift");
  EXPECT_EQ(shown_style(DrawingStyle::sketch, sim.world().read_singleton<PresentationStyle>()), DrawingStyle::outlined);
}

}  // namespace
}  // namespace sks::systems
