#pragma once
// What a session window or a headless frame loop draws the World with: the drawing and studio
// canvas (StrokeRenderer) or the presentation's site (PresentationView). The loop tells the view
// when a tick is about to run, so a view can keep what it needs to draw between two ticks.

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
};

}  // namespace sks::render
