#include "engine/input/input_gate.hpp"

#include <gtest/gtest.h>

namespace sks::input {
namespace {

struct RecordedTick {
  std::uint32_t tick;
  std::vector<InputEvent> events;
};

class MemoryRecorder : public InputRecorder {
 public:
  void record_events(std::uint32_t tick, std::span<const InputEvent> events) override {
    ticks.push_back({tick, {events.begin(), events.end()}});
  }
  std::vector<RecordedTick> ticks;
};

InputEvent key_event(std::int32_t key) {
  InputEvent e;
  e.kind = EventKind::key_down;
  e.key = key;
  return e;
}

TEST(InputGate, LiveEventsAreStampedWithTheConsumingTickAndRecordedFirst) {
  InputGate gate;
  MemoryRecorder recorder;
  gate.attach_recorder(&recorder);
  gate.submit(key_event('A'));
  gate.submit(key_event('B'));
  const auto first = gate.take(5);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].tick, 5u);
  EXPECT_EQ(first[1].key, 'B');
  EXPECT_TRUE(gate.take(6).empty());
  ASSERT_EQ(recorder.ticks.size(), 2u);
  EXPECT_EQ(recorder.ticks[0].events, std::vector<InputEvent>(first.begin(), first.end()));
  EXPECT_TRUE(recorder.ticks[1].events.empty());
}

TEST(InputGate, ReplayHandsOverEachTicksEventsInOrder) {
  InputTrack track;
  for (std::uint32_t t : {1u, 1u, 3u}) {
    InputEvent e = key_event(static_cast<std::int32_t>('A' + track.events.size()));
    e.tick = t;
    track.events.push_back(e);
  }
  track.tick_count = 4;
  InputGate gate;
  gate.play(track);
  EXPECT_TRUE(gate.replaying());
  EXPECT_TRUE(gate.take(0).empty());
  const auto one = gate.take(1);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0].key, 'A');
  EXPECT_EQ(one[1].key, 'B');
  EXPECT_TRUE(gate.take(2).empty());
  ASSERT_EQ(gate.take(3).size(), 1u);
}

}  // namespace
}  // namespace sks::input
