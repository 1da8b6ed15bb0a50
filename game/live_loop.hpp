#pragma once
// The loop of a live session, shared by `draw`, `studio` and `present`: poll the window, run the ticks that
// are due at the fixed rate with the gate's events (which the gate's recorder journals), close
// each tick with its state hash, draw between the last two ticks, swap. It ends when the window closes or on Ctrl+C /
// SIGTERM, with one last tick that takes what arrived since the previous one (the last key, the
// close itself), so the journal ends with everything the user did.
//
// Slow frames do not slow the session: every tick that is due runs (engine/time/fixed_timestep.hpp),
// each with the events that happened in its own sixtieth of a second, and the journal is
// written out at least once a wall-clock second however few ticks that second had.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "engine/input/event.hpp"
#include "engine/input/input_gate.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/platform/glfw_window.hpp"
#include "engine/platform/live_tablets.hpp"
#include "engine/sim/simulation.hpp"
#include "game/window_notices.hpp"
#include "systems/render/view.hpp"

namespace sks::game {

struct LiveSession {
  platform::GlfwWindow& window;
  input::InputGate& gate;
  journal::JournalWriter& writer;
  Simulation& simulation;
  render::View& view;
  // Pen tablets read live; none given: every tablet plugged in, through hidapi. The mouse is the
  // pen whenever no tablet pen is in range, and the loop says on stderr which input it uses.
  platform::LiveTablets* tablets = nullptr;
  // Said on the window's HUD and on stderr; none given: the loop keeps its own.
  WindowNotices* notices = nullptr;
  // A test's stand-in for a slow machine: every frame takes this much longer, blocking the loop
  // as a slow draw would.
  std::uint32_t frame_delay_ms = 0;
  // The window's keys and gestures, for the help that H or F1 shows.
  std::vector<std::string> help = {};
};

// Called after each tick with the events it took: for what lies outside the simulation (saving a
// document), never to change the World.
using TickObserver = std::function<void(std::uint32_t tick, std::span<const input::InputEvent> events)>;

void run_live_loop(const LiveSession& session, const TickObserver& after_tick = {});

// Ctrl+S: the live windows save their document or scene from the tick observer.
bool is_save_key(const input::InputEvent& e);
// H or F1 (without Ctrl): the help in every window.
bool is_help_key(const input::InputEvent& e);

// The window of a live session whose journal `writer` at `journal_path` is already open (so that a
// bad path fails before a window appears). When the window cannot open, there is no session: the
// empty journal is closed and removed, and the error goes on.
platform::GlfwWindow open_session_window(const platform::WindowOptions& options, journal::JournalWriter& writer,
                                         const std::filesystem::path& journal_path);

}  // namespace sks::game
