#include "engine/input/script_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "engine/input/keys.hpp"
#include "engine/input/quantize.hpp"
#include "engine/input/script.hpp"

namespace sks::input {

namespace {

// The shortest decimal that reads back as the same double: the quantized integers over their
// scale are exact binary fractions (1/256, 1/100 and 1/65535 steps), so parsing and quantizing
// it again gives the same integer.
std::string number(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string time_ms(std::uint64_t time_us) {
  char text[32];
  std::snprintf(text, sizeof text, "%llu.%03llu", static_cast<unsigned long long>(time_us / 1000),
                static_cast<unsigned long long>(time_us % 1000));
  return text;
}

std::string position(const InputEvent& e) {
  return number(static_cast<double>(e.x) / position_scale) + " " + number(static_cast<double>(e.y) / position_scale);
}

std::string modifiers(std::uint8_t mods) {
  std::string out;
  if ((mods & key_mod::ctrl) != 0) out += " ctrl";
  if ((mods & key_mod::shift) != 0) out += " shift";
  if ((mods & key_mod::alt) != 0) out += " alt";
  if ((mods & key_mod::super) != 0) out += " super";
  return out;
}

const char* button_name(std::uint8_t button) {
  switch (static_cast<MouseButton>(button)) {
    case MouseButton::right: return "right";
    case MouseButton::middle: return "middle";
    default: return "left";
  }
}

std::string pen_line(const InputEvent& e) {
  const char* action = e.kind == EventKind::pen_down   ? "down"
                       : e.kind == EventKind::pen_move ? "move"
                       : e.kind == EventKind::pen_up   ? "up"
                       : e.kind == EventKind::pen_hover ? "hover"
                                                         : "leave";
  std::string line = std::string("pen ") + action;
  if (e.kind == EventKind::pen_leave) return line;
  line += " " + position(e);
  if (e.kind == EventKind::pen_down || e.kind == EventKind::pen_move) line += " pressure " + number(static_cast<double>(e.pressure) / pressure_scale);
  line += " tilt " + number(static_cast<double>(e.tilt_x) / tilt_scale) + " " + number(static_cast<double>(e.tilt_y) / tilt_scale);
  if ((e.pen_flags & pen_flag::barrel) != 0) line += " barrel";
  if ((e.pen_flags & pen_flag::barrel2) != 0) line += " barrel2";
  if ((e.pen_flags & pen_flag::eraser) != 0) line += " eraser";
  return line;
}

std::string event_line(const InputEvent& e) {
  switch (e.kind) {
    case EventKind::pen_down:
    case EventKind::pen_move:
    case EventKind::pen_up:
    case EventKind::pen_hover:
    case EventKind::pen_leave: return pen_line(e);
    case EventKind::mouse_down: return "mouse down " + position(e) + " " + button_name(e.button) + modifiers(e.mods);
    case EventKind::mouse_up: return "mouse up " + position(e) + " " + button_name(e.button) + modifiers(e.mods);
    case EventKind::mouse_move: return "mouse move " + position(e) + " " + button_name(e.button) + modifiers(e.mods);
    case EventKind::scroll:
      return "scroll " + number(static_cast<double>(e.x) / position_scale) + " " + number(static_cast<double>(e.y) / position_scale);
    case EventKind::key_down: return "key down " + key_name(e.key) + modifiers(e.mods);
    case EventKind::key_up: return "key up " + key_name(e.key) + modifiers(e.mods);
    case EventKind::window_resize: return "window resize " + std::to_string(e.x) + " " + std::to_string(e.y);
    case EventKind::window_focus: return "window focus";
    case EventKind::window_blur: return "window blur";
    case EventKind::window_close: return "window close";
    default: return "";
  }
}

}  // namespace

std::string write_script(const InputTrack& track, std::string_view comment, std::uint32_t tick_rate) {
  std::string text;
  std::size_t start = 0;
  while (start <= comment.size() && !comment.empty()) {
    const std::size_t end = std::min(comment.find('\n', start), comment.size());
    text += "# " + std::string(comment.substr(start, end - start)) + "\n";
    start = end + 1;
  }
  for (const InputEvent& e : track.events) {
    const std::string line = event_line(e);
    if (line.empty()) throw ScriptError("tick " + std::to_string(e.tick) + ": an event of no kind a script has");
    text += "at " + std::to_string(e.tick) + " " + line + " time " + time_ms(e.time_us) + "\n";
  }
  if (track.tick_count > 0) text += "at " + std::to_string(track.tick_count - 1) + " end\n";
  const InputTrack back = parse_script(text, "the written script", tick_rate);
  for (std::size_t i = 0; i < track.events.size(); ++i)
    if (i >= back.events.size() || !(back.events[i] == track.events[i]))
      throw ScriptError("tick " + std::to_string(track.events[i].tick) + ": the " + to_string(track.events[i].kind) +
                        " event cannot be written as a script line that gives it back exactly (" + event_line(track.events[i]) + ")");
  if (back.events.size() != track.events.size() || back.tick_count != track.tick_count)
    throw ScriptError("the written script does not give back the track's " + std::to_string(track.events.size()) + " events and " +
                      std::to_string(track.tick_count) + " ticks");
  return text;
}

}  // namespace sks::input
