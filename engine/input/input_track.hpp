#pragma once
// A recorded or scripted session's input: events in tick order (file order within a tick) and
// the number of ticks the session lasts. Journals and scripts both become one.

#include <cstdint>
#include <span>
#include <vector>

#include "engine/input/event.hpp"

namespace sks::input {

struct InputTrack {
  std::vector<InputEvent> events;
  std::uint32_t tick_count = 0;

  // The events of `tick`, given that ticks are asked for in increasing order from `cursor`.
  std::span<const InputEvent> events_at(std::uint32_t tick, std::size_t& cursor) const {
    while (cursor < events.size() && events[cursor].tick < tick) ++cursor;
    const std::size_t first = cursor;
    while (cursor < events.size() && events[cursor].tick == tick) ++cursor;
    return std::span<const InputEvent>(events.data() + first, cursor - first);
  }
};

}  // namespace sks::input
