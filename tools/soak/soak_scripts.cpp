#include "tools/soak/soak_scripts.hpp"

#include <cmath>
#include <cstdio>

namespace sks::soak {

namespace {

class ScriptWriter {
 public:
  explicit ScriptWriter(int minutes) : end_(minutes * 60 * 60) {}

  bool more() const { return tick_ + 400 < end_; }
  void line(const char* format, double x, double y) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, format, x, y);
    text_ += "at " + std::to_string(tick_) + " " + buffer + "\n";
  }
  void key(const char* name) {
    text_ += "at " + std::to_string(tick_++) + " key " + name + "\n";
  }
  // One sample a tick from `from` to `to`, bulging sideways by `bow`, then a lift.
  void stroke(double fx, double fy, double tx, double ty, double bow, bool eraser = false) {
    const int samples = 24;
    for (int i = 0; i <= samples; ++i) {
      const double t = static_cast<double>(i) / samples;
      const double x = fx + (tx - fx) * t + bow * std::sin(3.14159265 * t);
      const double y = fy + (ty - fy) * t;
      if (i == 0) line(eraser ? "pen down %.1f %.1f pressure 0.6 eraser" : "pen down %.1f %.1f pressure 0.3", x, y);
      else line("pen move %.1f %.1f pressure 0.8", x, y);
      ++tick_;
    }
    line("pen up %.1f %.1f", tx, ty);
    tick_ += 6;
  }
  void wait(int ticks) { tick_ += ticks; }
  std::string done() { return text_ + "at " + std::to_string(end_) + " end\n"; }

 private:
  std::string text_;
  int tick_ = 10;
  int end_;
};

}  // namespace

std::string drawing_script(int minutes) {
  ScriptWriter w(minutes);
  for (int round = 0; w.more(); ++round) {
    for (int s = 0; s < 12 && w.more(); ++s) {
      const double x = 100.0 + 90.0 * s, y = 150.0 + 40.0 * (round % 8);
      w.stroke(x, y, x + 60.0, y + 300.0, 25.0 * ((s % 3) - 1));
    }
    w.stroke(80.0, 440.0, 1200.0, 445.0, 0.0, true);  // the eraser across every one of them
    w.key("Z ctrl");        // the erase taken back...
    w.key("Z ctrl shift");  // ...and done again: the erased strokes stay, hidden, for undo
    if (round % 4 == 3) {
      w.key("Z ctrl");      // and now and then further back and forward again
      w.key("Z ctrl");
      w.key("Z ctrl shift");
      w.key("Z ctrl shift");
    }
    w.wait(30);
  }
  return w.done();
}

std::string presentation_script(int minutes) {
  ScriptWriter w(minutes);
  // condominium_5 and condominium_4 from the entrance viewpoint (the shipped walkthrough's).
  const double targets[2][2] = {{738.0, 320.0}, {618.0, 300.0}};
  for (int round = 0; w.more(); ++round) {
    const double x = targets[round % 2][0], y = targets[round % 2][1];
    w.stroke(x, y, x + 1.0, y + 1.0, 0.0);  // a tap selects it
    w.stroke(x, y + 110.0, x, y - 70.0, 0.0);  // up: stretch
    w.wait(40);
    w.key("Z ctrl");
    w.wait(40);
    w.key("escape");
    w.key("right");  // the next viewpoint and, after the move, back
    w.wait(100);
    w.key("home");
    w.wait(100);
  }
  return w.done();
}

}  // namespace sks::soak
