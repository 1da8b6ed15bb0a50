#include "engine/ecs/snapshot.hpp"

#include <gtest/gtest.h>

#include "engine/ecs/world.hpp"
#include "tests/engine/ecs/test_components.hpp"

namespace sks::ecs {
namespace {

using test::Label;
using test::Position;

// Some work that uses the free list and the PRNG, so a snapshot must carry both.
void churn(World& w, int rounds) {
  for (int i = 0; i < rounds; ++i) {
    const int r = static_cast<int>(w.tick());
    const Entity e = w.create();
    w.emplace<Position>(e, Position{{w.prng().next_unit_float(), static_cast<float>(r)}});
    if (w.prng().next_below(3) == 0) w.emplace<Label>(e, Label{"r" + std::to_string(r), {r}});
    if (w.prng().next_below(2) == 0) {
      const auto& owners = w.pool<Position>().entities();
      w.destroy(owners[w.prng().next_below(static_cast<std::uint32_t>(owners.size()))]);
    }
    w.set_tick(w.tick() + 1);
  }
}

TEST(Snapshot, RestoreThenContinueEqualsUninterruptedRun) {
  World straight;
  churn(straight, 200);

  World resumed;
  churn(resumed, 80);
  const WorldSnapshot saved = resumed.snapshot();
  churn(resumed, 50);  // a detour that the restore must erase completely
  resumed.restore(saved);
  churn(resumed, 120);

  EXPECT_EQ(resumed.state_hash(HashMode::full).combined, straight.state_hash(HashMode::full).combined);
  EXPECT_EQ(resumed.state_hash().combined, straight.state_hash().combined);
  EXPECT_EQ(resumed.create(), straight.create()) << "free lists agree";
}

TEST(Snapshot, RestoreClearsPoolsMadeAfterTheSnapshot) {
  World w;
  w.emplace<Position>(w.create());
  const std::uint64_t hash = w.state_hash(HashMode::full).combined;
  const WorldSnapshot saved = w.snapshot();
  w.emplace<Label>(w.create(), Label{"late", {}});
  w.restore(saved);
  EXPECT_EQ(w.pool<Label>().size(), 0u);
  EXPECT_EQ(w.alive_count(), 1u);
  EXPECT_EQ(w.state_hash(HashMode::full).combined, hash);
}

TEST(Snapshot, SnapshotIsIndependentOfLaterChanges) {
  World w;
  const Entity e = w.create();
  w.emplace<Label>(e, Label{"before", {1}});
  const WorldSnapshot saved = w.snapshot();
  w.get<Label>(e).text = "after";
  w.restore(saved);
  EXPECT_EQ(w.read<Label>(e).text, "before");
}

}  // namespace
}  // namespace sks::ecs
