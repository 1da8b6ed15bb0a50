#include "game/window_playback.hpp"

#include "engine/time/fixed_timestep.hpp"
#include "game/draw/drawing_session.hpp"

namespace sks::game {

PlaybackTiming play_in_window(const WindowPlayback& p, const PlayedTickObserver& after_tick) {
  FixedTimestep timestep(tick_rate);
  const std::uint64_t start_us = p.window.time_us();
  std::uint64_t last_us = start_us;
  PlaybackTiming timing;
  const std::uint32_t hold_ticks = tick_rate;
  std::uint32_t held = 0;
  while (!p.window.should_close() && held < hold_ticks) {
    p.window.poll_events();
    const std::uint64_t now_us = p.window.time_us();
    const std::uint32_t due = timestep.advance(static_cast<double>(now_us - last_us) * 1e-6, p.speed);
    last_us = now_us;
    for (std::uint32_t i = 0; i < due; ++i) {
      if (p.player.finished()) {
        ++held;
        continue;
      }
      p.view.before_tick(p.simulation.world());
      const std::uint32_t tick = p.player.step();
      if (after_tick) after_tick(tick);
      if (p.player.finished()) timing.played_seconds = static_cast<double>(p.window.time_us() - start_us) * 1e-6;
    }
    const platform::PixelSize size = p.window.framebuffer_size();
    p.view.draw(p.simulation.world(), size.width, size.height, p.player.finished() ? 1.0 : timestep.interpolation());
    p.window.swap_buffers();
    ++timing.frames;
  }
  timing.seconds = static_cast<double>(p.window.time_us() - start_us) * 1e-6;
  return timing;
}

}  // namespace sks::game
