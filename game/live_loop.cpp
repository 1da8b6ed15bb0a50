#include "game/live_loop.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "engine/input/keys.hpp"
#include "engine/platform/hidapi_enumerator.hpp"
#include "engine/time/fixed_timestep.hpp"
#include "game/draw/drawing_session.hpp"

namespace sks::game {

namespace {

// Ctrl+C in the terminal ends the session like closing the window: the journal is closed whole.
volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }

constexpr std::uint64_t flush_every_us = 1'000'000;

void run_tick(const LiveSession& s, const TickObserver& after_tick, std::uint64_t until_us) {
  s.view.before_tick(s.simulation.world());
  const std::uint32_t tick = s.simulation.next_tick();
  const std::span<const input::InputEvent> events = s.gate.take(tick, until_us);
  s.simulation.step(events);
  try {
    s.writer.end_tick(tick, s.simulation.world().state_hash());
  } catch (const std::runtime_error&) {
    // The writer has stopped and says why (say_if_recording_stopped); the session goes on.
  }
  for (const input::InputEvent& e : events)
    if (is_help_key(e)) s.view.toggle_help();
  if (after_tick) after_tick(tick, events);
}

// Where tablets are looked for when hidapi cannot start: nowhere, and the mouse is the pen.
class NoHidDevices final : public platform::HidEnumerator {
 public:
  std::vector<platform::HidDeviceInfo> enumerate() override { return {}; }
};

// Tablets are optional: a machine where hidapi cannot start still draws with the mouse.
std::unique_ptr<platform::HidEnumerator> tablet_enumerator() {
  try {
    return std::make_unique<platform::HidapiEnumerator>();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pen tablets cannot be read: %s\n", e.what());
    return std::make_unique<NoHidDevices>();
  }
}

void say_what_changed(platform::LiveTablets& tablets) {
  for (const std::string& message : tablets.take_messages()) std::fprintf(stderr, "%s\n", message.c_str());
}

void submit_pen_events(const LiveSession& s, platform::LiveTablets& tablets, std::vector<input::InputEvent>& pen_events) {
  pen_events.clear();
  tablets.poll(pen_events);
  for (const input::InputEvent& e : pen_events) s.gate.submit(e);
  say_what_changed(tablets);
}

// The ticks due this frame, each taking the events that happened before its end on the window's
// clock; the last one due takes everything that has come. Catch-up stops once the ticks have used
// the timestep's budget of wall time, leaving the rest due for the next frame.
std::uint32_t run_due_ticks(const LiveSession& s, const TickObserver& after_tick, FixedTimestep& timestep, std::uint64_t now_us) {
  const auto budget_us = static_cast<std::uint64_t>(timestep.limits().max_catch_up_seconds * 1e6);
  const std::uint64_t started_us = s.window.time_us();
  std::uint32_t ran = 0;
  while (timestep.take_tick()) {
    const auto behind_us = static_cast<std::uint64_t>(timestep.behind_seconds() * 1e6);
    const std::uint64_t until_us =
        timestep.ticks_due() == 0 ? input::InputGate::everything : now_us - std::min(now_us, behind_us);
    run_tick(s, after_tick, until_us);
    ++ran;
    if (s.window.time_us() - started_us > budget_us) break;
  }
  return ran;
}

// Said once when the loop starts dropping time, so the presenter knows why a move jumped.
class DroppedTime {
 public:
  void check(const FixedTimestep& timestep, WindowNotices& notices) {
    if (timestep.dropped_seconds() <= said_seconds_ + 0.05) return;
    char text[160];
    std::snprintf(text, sizeof text, "behind: %.1f s of real time skipped (this machine could not keep 60 ticks a second)",
                  timestep.dropped_seconds());
    notices.say(text);
    said_seconds_ = timestep.dropped_seconds();
  }

 private:
  double said_seconds_ = 0.0;
};

// A journal that can no longer be written (a full disk) stops the recording, not the session: said
// once on stderr and kept on the HUD, with what the journal still holds.
void say_if_recording_stopped(const LiveSession& s, WindowNotices& notices, bool& said) {
  if (said || s.writer.failure().empty()) return;
  said = true;
  const std::uint32_t ticks = s.writer.ticks_written();
  notices.keep("recording stopped: " + s.writer.failure() + "; " +
               (ticks == 0 ? std::string("no tick was recorded") : "ticks 0.." + std::to_string(ticks - 1) + " are in it, intact") +
               "; the session goes on unrecorded");
}

}  // namespace

platform::GlfwWindow open_session_window(const platform::WindowOptions& options, journal::JournalWriter& writer,
                                         const std::filesystem::path& journal_path) {
  try {
    return platform::GlfwWindow(options);
  } catch (...) {
    writer.close();
    std::filesystem::remove(journal_path);
    throw;
  }
}

bool is_save_key(const input::InputEvent& e) {
  return e.kind == input::EventKind::key_down && e.key == 'S' && (e.mods & input::key_mod::ctrl) != 0;
}

bool is_help_key(const input::InputEvent& e) {
  return e.kind == input::EventKind::key_down && (e.key == 'H' || e.key == input::key::f1) && (e.mods & input::key_mod::ctrl) == 0;
}

void run_live_loop(const LiveSession& s, const TickObserver& after_tick) {
  std::unique_ptr<platform::HidEnumerator> enumerator;
  std::optional<platform::LiveTablets> own_tablets;
  if (s.tablets == nullptr) {
    enumerator = tablet_enumerator();
    own_tablets.emplace(*enumerator, platform::open_hidraw_device, [&window = s.window] { return window.time_us(); });
  }
  platform::LiveTablets& tablets = s.tablets != nullptr ? *s.tablets : *own_tablets;
  WindowNotices own_notices;
  WindowNotices& notices = s.notices != nullptr ? *s.notices : own_notices;
  // While a tablet pen is in range, the system pointer it moves is the same pen again.
  s.window.set_event_sink([&gate = s.gate, &tablets](const input::InputEvent& e) {
    if (!(input::is_mouse(e.kind) && tablets.pen_in_range())) gate.submit(e);
  });
  std::vector<input::InputEvent> pen_events;
  submit_pen_events(s, tablets, pen_events);
  std::fprintf(stderr, "input: %s\n", tablets.input_description().c_str());
  s.view.set_help(s.help);
  if (!s.help.empty() && !notices.pending()) notices.say("H or F1: keys and gestures");  // what the scene said goes first
  FixedTimestep timestep(tick_rate);
  DroppedTime dropped;
  const std::uint64_t first_us = s.window.time_us();
  std::uint64_t last_us = first_us, flushed_us = first_us;
  std::uint32_t ticks = 0, frames = 0;
  bool recording_stopped_said = false;
  stop_requested = 0;
  // Back to the handlers before (remove_temporaries_on_signals) once the loop is over.
  const auto previous_int = std::signal(SIGINT, request_stop);
  const auto previous_term = std::signal(SIGTERM, request_stop);
  while (!s.window.should_close() && stop_requested == 0) {
    s.window.poll_events();
    submit_pen_events(s, tablets, pen_events);
    const std::uint64_t now_us = s.window.time_us();
    timestep.add(static_cast<double>(now_us - last_us) * 1e-6);
    last_us = now_us;
    ticks += run_due_ticks(s, after_tick, timestep, now_us);
    if (now_us - flushed_us >= flush_every_us) {
      try {
        s.writer.flush();
      } catch (const std::runtime_error&) {
        // Said just below, from the writer's failure().
      }
      flushed_us = now_us;
    }
    say_if_recording_stopped(s, notices, recording_stopped_said);
    dropped.check(timestep, notices);
    s.view.set_notice(notices.line(now_us));
    const platform::PixelSize size = s.window.framebuffer_size();
    s.view.draw(s.simulation.world(), size.width, size.height, timestep.interpolation());
    if (s.frame_delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(s.frame_delay_ms));
    s.window.swap_buffers();
    ++frames;
  }
  s.window.poll_events();
  run_tick(s, after_tick, input::InputGate::everything);
  ++ticks;
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  const double seconds = static_cast<double>(s.window.time_us() - first_us) * 1e-6;
  std::fprintf(stderr, "window: %u ticks and %u frames in %.1f s (%.1f ticks and %.1f frames a second), %.1f s dropped\n", ticks,
               frames, seconds, seconds > 0.0 ? ticks / seconds : 0.0, seconds > 0.0 ? frames / seconds : 0.0,
               timestep.dropped_seconds());
}

}  // namespace sks::game
