#pragma once
// Every outside event reaches the simulation through InputGate::take, and nowhere else. Live, the
// platform submits quantized events as they happen and take() stamps them with the consuming
// tick; replaying, take() hands over a track's events for that tick. Either way the recorder, if
// one is attached, writes them before the simulation sees them (Quake III's journal).
//
// Live, a tick takes the events that happened before its end (`until_us`, on the events' clock):
// when a slow frame makes the loop run 15 ticks at once, each of them gets the events of its own
// sixtieth of a second, not the first one all of them. Events keep their submitted order.

#include <cstdint>
#include <span>
#include <vector>

#include "engine/input/event.hpp"
#include "engine/input/input_track.hpp"

namespace sks::input {

class InputRecorder {
 public:
  virtual ~InputRecorder() = default;
  virtual void record_events(std::uint32_t tick, std::span<const InputEvent> events) = 0;
};

class InputGate {
 public:
  static constexpr std::uint64_t everything = ~std::uint64_t{0};

  void submit(const InputEvent& live_event) { pending_.push_back(live_event); }
  void play(const InputTrack& track) {
    track_ = &track;
    cursor_ = 0;
  }
  // Back to live input after a track (a recovered session goes on where its journal ended).
  void go_live() { track_ = nullptr; }
  void attach_recorder(InputRecorder* recorder) { recorder_ = recorder; }
  bool replaying() const { return track_ != nullptr; }

  std::span<const InputEvent> take(std::uint32_t tick, std::uint64_t until_us = everything) {
    current_.clear();
    if (track_ != nullptr) {
      const auto recorded = track_->events_at(tick, cursor_);
      current_.assign(recorded.begin(), recorded.end());
    } else if (until_us == everything) {
      current_.swap(pending_);
    } else {
      held_.clear();
      for (const InputEvent& e : pending_) (e.time_us <= until_us ? current_ : held_).push_back(e);
      pending_.swap(held_);
    }
    for (InputEvent& e : current_) e.tick = tick;
    if (recorder_ != nullptr) recorder_->record_events(tick, current_);
    return current_;
  }

 private:
  std::vector<InputEvent> pending_;
  std::vector<InputEvent> current_;
  std::vector<InputEvent> held_;
  const InputTrack* track_ = nullptr;
  std::size_t cursor_ = 0;
  InputRecorder* recorder_ = nullptr;
};

}  // namespace sks::input
