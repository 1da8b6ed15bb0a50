#include "engine/input/script.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/quoted_text.hpp"
#include "engine/input/keys.hpp"
#include "engine/input/quantize.hpp"

namespace sks::input {

namespace {

constexpr double max_coordinate = 1.0e6;
constexpr std::uint32_t max_tick = 1u << 31;

// 1 for 1.0, 1e+06 for 1000000: a range as a person writes it.
std::string shortest(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '#') ++i;
    tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

// State that carries from one line to the next, and the cursor over the current line.
class LineParser {
 public:
  LineParser(std::string_view source, std::uint32_t tick_rate, const SessionLength& longest)
      : source_(source), tick_rate_(tick_rate), longest_(longest) {}

  void parse_line(std::string_view line, std::size_t line_number, InputTrack& track) {
    tokens_ = split_tokens(line);
    next_ = 0;
    line_number_ = line_number;
    if (tokens_.empty()) return;
    expect_word("at");
    const std::uint32_t tick = read_tick();
    if (tick >= longest_.tick_limit(tick_rate_)) fail(longest_.past(tick, tick_rate_));
    if (ended_) fail("event after the script's `end`");
    if (tick < last_tick_) fail("tick " + std::to_string(tick) + " comes before tick " + std::to_string(last_tick_) + " of an earlier line");
    last_tick_ = tick;
    const std::string_view device = read_word("a device: pen, mouse, scroll, key, window or end");
    if (device == "end") {
      ended_ = true;
      track.tick_count = std::max(track.tick_count, tick + 1);
    } else {
      parse_device(device, tick, track);
    }
    if (next_ < tokens_.size()) fail("unexpected " + quote_word(tokens_[next_]));
    if (!ended_) track.tick_count = std::max(track.tick_count, tick + 1);
  }

 private:
  void parse_device(std::string_view device, std::uint32_t tick, InputTrack& track) {
    InputEvent e;
    e.tick = tick;
    e.time_us = default_time_us(tick);
    if (device == "pen") {
      parse_pen(e);
      track.events.push_back(e);
    } else if (device == "mouse") {
      parse_mouse(e);
      track.events.push_back(e);
    } else if (device == "scroll") {
      e.kind = EventKind::scroll;
      e.x = quantize_scroll(read_number("horizontal scroll steps", -1e4, 1e4));
      e.y = quantize_scroll(read_number("vertical scroll steps", -1e4, 1e4));
      read_time_option(e, "scroll");
      track.events.push_back(e);
    } else if (device == "key") {
      parse_key(e, track);
    } else if (device == "window") {
      parse_window(e);
      track.events.push_back(e);
    } else {
      fail("unknown device " + quote_word(device) + " (pen, mouse, scroll, key, window or end)");
    }
  }

  void parse_pen(InputEvent& e) {
    const std::string_view action = read_word("a pen action: down, move, up, hover or leave");
    if (action == "down") e.kind = EventKind::pen_down;
    else if (action == "move") e.kind = EventKind::pen_move;
    else if (action == "up") e.kind = EventKind::pen_up;
    else if (action == "hover") e.kind = EventKind::pen_hover;
    else if (action == "leave") e.kind = EventKind::pen_leave;
    else fail("unknown pen action " + quote_word(action) + " (down, move, up, hover or leave)");
    if (e.kind == EventKind::pen_leave) {
      stroke_eraser_ = false;
      read_time_option(e, "pen leave");
      return;
    }
    e.x = quantize_position(read_number("x in pixels", -max_coordinate, max_coordinate));
    e.y = quantize_position(read_number("y in pixels", -max_coordinate, max_coordinate));
    if (e.kind == EventKind::pen_down) stroke_eraser_ = false;
    bool barrel = false;
    bool barrel2 = false;
    bool eraser = false;
    while (next_ < tokens_.size()) {
      const std::string_view option = tokens_[next_++];
      if (option == "pressure") pen_pressure_ = read_number("pressure 0..1", 0.0, 1.0);
      else if (option == "tilt") {
        pen_tilt_x_ = read_number("tilt x in degrees", -90.0, 90.0);
        pen_tilt_y_ = read_number("tilt y in degrees", -90.0, 90.0);
      } else if (option == "time") e.time_us = read_time();
      else if (option == "barrel") barrel = true;
      else if (option == "barrel2") barrel2 = true;
      else if (option == "eraser") eraser = true;
      else fail("unknown pen option " + quote_word(option) + " (pressure, tilt, time, barrel, barrel2, eraser)");
    }
    if (eraser && e.kind == EventKind::pen_down) stroke_eraser_ = true;
    const bool touching = e.kind == EventKind::pen_down || e.kind == EventKind::pen_move;
    e.pen_flags = pen_flag::in_range;
    if (touching) e.pen_flags |= pen_flag::tip;
    if (barrel) e.pen_flags |= pen_flag::barrel;
    if (barrel2) e.pen_flags |= pen_flag::barrel2;
    if (eraser || (stroke_eraser_ && e.kind != EventKind::pen_hover)) e.pen_flags |= pen_flag::eraser;
    e.pressure = touching ? quantize_pressure(pen_pressure_) : 0;
    e.tilt_x = quantize_tilt(pen_tilt_x_);
    e.tilt_y = quantize_tilt(pen_tilt_y_);
    if (e.kind == EventKind::pen_up) stroke_eraser_ = false;
  }

  void parse_mouse(InputEvent& e) {
    const std::string_view action = read_word("a mouse action: down, up or move");
    if (action == "down") e.kind = EventKind::mouse_down;
    else if (action == "up") e.kind = EventKind::mouse_up;
    else if (action == "move") e.kind = EventKind::mouse_move;
    else fail("unknown mouse action " + quote_word(action) + " (down, up or move)");
    e.x = quantize_position(read_number("x in pixels", -max_coordinate, max_coordinate));
    e.y = quantize_position(read_number("y in pixels", -max_coordinate, max_coordinate));
    while (next_ < tokens_.size()) {
      const std::string_view option = tokens_[next_++];
      if (option == "left") e.button = static_cast<std::uint8_t>(MouseButton::left);
      else if (option == "right") e.button = static_cast<std::uint8_t>(MouseButton::right);
      else if (option == "middle") e.button = static_cast<std::uint8_t>(MouseButton::middle);
      else if (const auto mod = modifier(option)) e.mods |= *mod;
      else if (option == "time") e.time_us = read_time();
      else fail("unknown mouse option " + quote_word(option) + " (left, right, middle, ctrl, shift, alt, super, time)");
    }
  }

  void parse_key(InputEvent& e, InputTrack& track) {
    std::string_view first = read_word("a key name, or down/up and a key name");
    bool press = true;
    if ((first == "down" || first == "up") && next_ < tokens_.size() && key_from_name(tokens_[next_]).has_value()) {
      press = false;
      e.kind = first == "down" ? EventKind::key_down : EventKind::key_up;
      first = tokens_[next_++];
    }
    const auto code = key_from_name(first);
    if (!code) fail("unknown key " + quote_word(first));
    e.key = *code;
    while (next_ < tokens_.size()) {
      const std::string_view option = tokens_[next_++];
      if (option == "time") {
        e.time_us = read_time();
        continue;
      }
      const auto mod = modifier(option);
      if (!mod) fail("unknown key option " + quote_word(option) + " (ctrl, shift, alt, super, time)");
      e.mods |= *mod;
    }
    if (!press) {
      track.events.push_back(e);
      return;
    }
    e.kind = EventKind::key_down;
    track.events.push_back(e);
    e.kind = EventKind::key_up;
    track.events.push_back(e);
  }

  void parse_window(InputEvent& e) {
    const std::string_view action = read_word("a window action: resize, focus, blur or close");
    if (action == "resize") {
      e.kind = EventKind::window_resize;
      e.x = static_cast<std::int32_t>(read_number("width in pixels", 1, 16384));
      e.y = static_cast<std::int32_t>(read_number("height in pixels", 1, 16384));
    } else if (action == "focus") e.kind = EventKind::window_focus;
    else if (action == "blur") e.kind = EventKind::window_blur;
    else if (action == "close") e.kind = EventKind::window_close;
    else fail("unknown window action " + quote_word(action) + " (resize, focus, blur or close)");
    read_time_option(e, "window");
  }

  // `time MS`: the device timestamp, to the microsecond.
  std::uint64_t read_time() { return static_cast<std::uint64_t>(std::llround(read_number("time in ms", 0.0, 1e12) * 1000.0)); }

  // Lines whose only option is `time MS`.
  void read_time_option(InputEvent& e, const char* device) {
    if (next_ >= tokens_.size()) return;
    const std::string_view option = tokens_[next_++];
    if (option != "time") fail("unknown " + std::string(device) + " option " + quote_word(option) + " (time)");
    e.time_us = read_time();
  }

  static std::optional<std::uint8_t> modifier(std::string_view word) {
    if (word == "ctrl") return key_mod::ctrl;
    if (word == "shift") return key_mod::shift;
    if (word == "alt") return key_mod::alt;
    if (word == "super") return key_mod::super;
    return std::nullopt;
  }

  std::uint64_t default_time_us(std::uint32_t tick) const {
    return (std::uint64_t{tick} * 1000000u + tick_rate_ / 2) / tick_rate_;
  }

  std::string_view read_word(const std::string& wanted) {
    if (next_ >= tokens_.size()) fail("expected " + wanted + " at the end of the line");
    return tokens_[next_++];
  }

  void expect_word(std::string_view word) {
    const std::string_view got = read_word(quote_word(word));
    if (got != word) fail("expected " + quote_word(word) + ", found " + quote_word(got));
  }

  std::uint32_t read_tick() {
    const std::string_view token = read_word("a tick number");
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error != std::errc() || end != token.data() + token.size() || value > max_tick)
      fail(quote_word(token) + " is not a tick number (0 to " + std::to_string(max_tick) + ")");
    return static_cast<std::uint32_t>(value);
  }

  double read_number(const std::string& what, double lo, double hi) {
    const std::string_view token = read_word(what);
    double value = 0.0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(value))
      fail(quote_word(token) + " is not a number (" + what + ")");
    if (value < lo || value > hi)
      fail(quote_word(token) + " is outside " + shortest(lo) + " to " + shortest(hi) + " (" + what + ")");
    return value;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw ScriptError(std::string(source_) + ":" + std::to_string(line_number_) + ": " + message);
  }

  std::string_view source_;
  std::uint32_t tick_rate_;
  SessionLength longest_;
  std::vector<std::string_view> tokens_;
  std::size_t next_ = 0;
  std::size_t line_number_ = 0;
  std::uint32_t last_tick_ = 0;
  bool ended_ = false;
  double pen_pressure_ = 1.0;
  double pen_tilt_x_ = 0.0;
  double pen_tilt_y_ = 0.0;
  bool stroke_eraser_ = false;
};

}  // namespace

InputTrack parse_script(std::string_view text, std::string_view source_name, std::uint32_t tick_rate, const SessionLength& longest) {
  if (tick_rate == 0) throw ScriptError(std::string(source_name) + ": tick rate must be positive");
  InputTrack track;
  LineParser parser(source_name, tick_rate, longest);
  // A binary file is refused as one before any of its lines is read as words.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw ScriptError(std::string(source_name) + ":" + std::to_string(line) + ": a NUL byte: this is not a text script");
  }
  std::size_t line_number = 1;
  std::size_t start = 0;
  while (start <= text.size()) {
    // LF, CRLF and a lone CR (old Mac editors) each end a line.
    std::size_t end = text.find_first_of("\r\n", start);
    if (end == std::string_view::npos) end = text.size();
    parser.parse_line(text.substr(start, end - start), line_number, track);
    start = end + (text.substr(end, 2) == "\r\n" ? 2 : 1);
    ++line_number;
  }
  return track;
}

void require_something_to_play(const InputTrack& track, std::string_view source_name) {
  if (track.events.empty() && track.tick_count == 0)
    throw ScriptError(std::string(source_name) + ": holds no event and no `end` (only blank lines and comments): nothing to play");
}

InputTrack load_script(const std::string& path, std::uint32_t tick_rate, const SessionLength& longest) {
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  InputTrack track = parse_script(text, path, tick_rate, longest);
  require_something_to_play(track, path);
  return track;
}

}  // namespace sks::input
