#include "systems/posture/beam_chain.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace sks::posture {
namespace {

// A straight branch pointing up from its tail at (640, 400): head first.
std::vector<glm::vec2> upright(int nodes, float length) {
  std::vector<glm::vec2> chain;
  for (int i = 0; i < nodes; ++i)
    chain.emplace_back(640.0f, 400.0f - length * static_cast<float>(nodes - 1 - i) / static_cast<float>(nodes - 1));
  return chain;
}

TEST(BeamChain, TheTailIsClampedAndASidewaysPushBendsTheHeadThatWay) {
  const std::vector<glm::vec2> chain = upright(5, 200.0f);
  const std::vector<float> widths(5, 20.0f);
  const std::vector<glm::vec2> bent = bend_chain(chain, widths, {10, 0});
  EXPECT_EQ(bent.back(), chain.back()) << "the tail does not move at all";
  EXPECT_GT(bent[0].x, 645.0f) << "the head follows the push";
  EXPECT_LE(glm::length(bent[0] - chain[0]), 10.0f + 1e-3f) << "never farther than the tool";
  for (std::size_t i = 0; i + 1 < bent.size(); ++i)
    EXPECT_LE(bent[i].x - 640.0f, bent[0].x - 640.0f + 1e-3f) << "a cantilever bends most at its free end";
  // Bending is not translation: the beam lengths stay about the same.
  for (std::size_t i = 0; i + 1 < bent.size(); ++i)
    EXPECT_NEAR(glm::length(bent[i] - bent[i + 1]), 50.0f, 0.5f);
}

TEST(BeamChain, AWideBranchMovesLessThanAThinOne) {
  const std::vector<glm::vec2> chain = upright(5, 200.0f);
  const std::vector<glm::vec2> thin = bend_chain(chain, std::vector<float>(5, 15.0f), {10, 0});
  const std::vector<glm::vec2> wide = bend_chain(chain, std::vector<float>(5, 60.0f), {10, 0});
  EXPECT_LT(glm::length(wide[0] - chain[0]), 0.6f * glm::length(thin[0] - chain[0]));
  EXPECT_GT(glm::length(wide[0] - chain[0]), 1.0f) << "heavy, not immovable";
}

TEST(BeamChain, ThinPartsBendMoreThanThickOnes) {
  // Thick near the tail, thin at the head: the bend happens up top.
  const std::vector<glm::vec2> chain = upright(5, 200.0f);
  const std::vector<float> tapered{10.0f, 15.0f, 25.0f, 40.0f, 60.0f};
  const std::vector<glm::vec2> bent = bend_chain(chain, tapered, {10, 0});
  EXPECT_LT(bent[3].x - 640.0f, 0.1f * (bent[0].x - 640.0f));
}

TEST(BeamChain, PullingAlongTheBranchStretchesIt) {
  const std::vector<glm::vec2> chain = upright(3, 100.0f);
  const std::vector<glm::vec2> pulled = bend_chain(chain, std::vector<float>(3, 20.0f), {0, -10});
  EXPECT_LT(pulled[0].y, chain[0].y - 2.0f) << "the head goes up";
  EXPECT_NEAR(pulled[0].x, 640.0f, 1e-3f) << "and does not bend";
  const std::vector<glm::vec2> pushed = bend_chain(chain, std::vector<float>(3, 20.0f), {0, 10});
  EXPECT_GT(pushed[0].y, chain[0].y + 2.0f) << "pushing it in shrinks it";
}

TEST(BeamChain, NoPushNoChangeAndDegenerateChainsComeBackAsTheyWere) {
  const std::vector<glm::vec2> chain = upright(4, 120.0f);
  EXPECT_EQ(bend_chain(chain, std::vector<float>(4, 20.0f), {0, 0}), chain);
  const std::vector<glm::vec2> one{{1, 2}};
  EXPECT_EQ(bend_chain(one, std::vector<float>{5.0f}, {3, 3}), one);
  const std::vector<glm::vec2> collapsed{{5, 5}, {5, 5}};
  EXPECT_EQ(bend_chain(collapsed, std::vector<float>{5.0f, 5.0f}, {3, 3}), collapsed);
}

}  // namespace
}  // namespace sks::posture
