#pragma once
// The X server's own time and position of each input event, which GLFW does not pass on. A window
// whose frames are slow gets its events in one burst a frame; stamped when they are polled, a
// stroke's samples would lie 0.1 ms apart and its speed and duration would be nonsense. Before
// GLFW takes the queued events, scan() notes the server time (and, for buttons, the position) of
// each one; GLFW's callbacks, which come in the same order, then take their own.
//
// Server times are milliseconds on the server's clock; they are mapped onto the window's clock
// (microseconds) through one exchange at the start, and are never later than now nor earlier
// than the previous mapped time. Where GLFW is not on X11, or the exchange fails, nothing is
// noted and callers stamp events when they see them.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>

struct GLFWwindow;

namespace sks::platform {

enum class X11EventKind : std::uint8_t { motion, button_press, button_release, key_press, key_release };

struct X11EventStamp {
  std::uint64_t time_us = 0;  // on the window's clock
  int x = 0;                  // window coordinates, where the event has them
  int y = 0;
};

class X11EventTimes {
 public:
  using Clock = std::function<std::uint64_t()>;
  X11EventTimes(GLFWwindow* window, Clock now_us);

  bool available() const { return display_ != nullptr; }

  // Reads what the server has sent, without taking any event off the queue, and notes every
  // input event for this window.
  void scan();
  // The next noted event of `kind` whose detail (motion: x and y; button: the X button number;
  // key: the keycode) matches; the noted events before it are dropped (GLFW made no callback of
  // them). Nothing when none matches.
  std::optional<X11EventStamp> take(X11EventKind kind, int detail_a, int detail_b = 0);
  // After GLFW has taken the queue: what is still noted was not for a callback.
  void forget() { noted_.clear(); }

  struct Noted {
    X11EventKind kind;
    int a = 0;
    int b = 0;
    int x = 0;
    int y = 0;
    std::uint32_t server_ms = 0;
  };

 private:
  std::uint64_t to_window_clock(std::uint32_t server_ms);

  void* display_ = nullptr;  // Display*, kept opaque so that no X11 macro leaks out of this module
  unsigned long window_ = 0;
  Clock now_us_;
  std::uint32_t sync_server_ms_ = 0;
  std::uint64_t sync_window_us_ = 0;
  std::uint64_t last_us_ = 0;
  std::deque<Noted> noted_;
};

}  // namespace sks::platform
