#include "game/live_loop.hpp"

#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <vector>

#include "engine/platform/hidapi_enumerator.hpp"
#include "engine/time/fixed_timestep.hpp"
#include "game/session.hpp"

namespace sks::game {

namespace {

// Ctrl+C in the terminal ends the session like closing the window: the journal is closed whole.
volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }

void run_tick(const LiveSession& s, const TickObserver& after_tick) {
  s.view.before_tick(s.simulation.world());
  const std::uint32_t tick = s.simulation.next_tick();
  const std::span<const input::InputEvent> events = s.gate.take(tick);
  s.simulation.step(events);
  s.writer.end_tick(tick, s.simulation.world().state_hash());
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

void run_live_loop(const LiveSession& s, const TickObserver& after_tick) {
  std::unique_ptr<platform::HidEnumerator> enumerator;
  std::optional<platform::LiveTablets> own_tablets;
  if (s.tablets == nullptr) {
    enumerator = tablet_enumerator();
    own_tablets.emplace(*enumerator, platform::open_hidraw_device, [&window = s.window] { return window.time_us(); });
  }
  platform::LiveTablets& tablets = s.tablets != nullptr ? *s.tablets : *own_tablets;
  // While a tablet pen is in range, the system pointer it moves is the same pen again.
  s.window.set_event_sink([&gate = s.gate, &tablets](const input::InputEvent& e) {
    if (!(input::is_mouse(e.kind) && tablets.pen_in_range())) gate.submit(e);
  });
  std::vector<input::InputEvent> pen_events;
  tablets.poll(pen_events);
  for (const input::InputEvent& e : pen_events) s.gate.submit(e);
  say_what_changed(tablets);
  std::fprintf(stderr, "input: %s\n", tablets.input_description().c_str());
  FixedTimestep timestep(tick_rate);
  std::uint64_t last_us = s.window.time_us();
  stop_requested = 0;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  while (!s.window.should_close() && stop_requested == 0) {
    s.window.poll_events();
    pen_events.clear();
    tablets.poll(pen_events);
    for (const input::InputEvent& e : pen_events) s.gate.submit(e);
    say_what_changed(tablets);
    const std::uint64_t now_us = s.window.time_us();
    const std::uint32_t due = timestep.advance(static_cast<double>(now_us - last_us) * 1e-6);
    last_us = now_us;
    for (std::uint32_t i = 0; i < due; ++i) run_tick(s, after_tick);
    const platform::PixelSize size = s.window.framebuffer_size();
    s.view.draw(s.simulation.world(), size.width, size.height, timestep.interpolation());
    s.window.swap_buffers();
  }
  s.window.poll_events();
  run_tick(s, after_tick);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace sks::game
