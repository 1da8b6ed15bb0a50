#pragma once
// What a session window or a headless frame loop draws the World with: the drawing and studio
// canvas (StrokeRenderer) or the presentation's site (PresentationView). The loop tells the view
// when a tick is about to run, so a view can keep what it needs to draw between two ticks.

#include <string>
#include <utility>
#include <vector>

#include "engine/ecs/world.hpp"

namespace sks::render {

class View {
 public:
  virtual ~View() = default;

  // Before each tick, with the World as the previous tick left it.
  virtual void before_tick(const ecs::World& world) { (void)world; }
  // One frame into the current framebuffer. `between_ticks` in [0, 1]: how far real time is from
  // the last tick towards the next (1 draws the last tick exactly).
  virtual void draw(const ecs::World& world, int framebuffer_width, int framebuffer_height, double between_ticks) = 0;

  // A line from outside the World that the window shows with the next frames (a save's result,
  // time the loop dropped); empty shows none. The session loop sets it, never the simulation.
  void set_notice(std::string text) { notice_ = std::move(text); }
  const std::string& notice() const { return notice_; }

  // The window's keys and gestures, one line each, shown under the HUD while help is on (H or F1).
  void set_help(std::vector<std::string> lines) { help_ = std::move(lines); }
  void toggle_help() { help_shown_ = !help_shown_; }
  // A live window's view has help; frames written off-screen or replayed show none of its words.
  bool in_live_window() const { return !help_.empty(); }
  // What is shown now: the lines while help is on, else none.
  const std::vector<std::string>& shown_help() const {
    static const std::vector<std::string> none;
    return help_shown_ ? help_ : none;
  }

 private:
  std::string notice_;
  std::vector<std::string> help_;
  bool help_shown_ = false;
};

}  // namespace sks::render
