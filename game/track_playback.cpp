#include "game/track_playback.hpp"

#include <cstdio>
#include <exception>

#include "engine/platform/glfw_window.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/anti_aliasing.hpp"
#include "game/progress_bar.hpp"

namespace sks::game {

namespace {

std::optional<platform::GlfwWindow> open_window(const TrackPlayback& p, const std::string& title) {
  platform::WindowOptions options;
  options.title = title;
  options.width = p.width;
  options.height = p.height;
  set_window_samples(options, p.samples);
  try {
    return std::optional<platform::GlfwWindow>(std::in_place, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: no window (%s), playing off-screen as with --headless\n", p.what, e.what());
    return std::nullopt;
  }
}

}  // namespace

std::optional<PlaybackTiming> play_track_in_window(const TrackPlayback& p, const std::string& title) {
  std::optional<platform::GlfwWindow> window = open_window(p, title);
  if (!window) return std::nullopt;
  window->make_current();
  const std::unique_ptr<render::View> view = p.make_view(window->gl());
  const std::uint32_t ticks = p.player.tick_count();
  return play_in_window({*window, p.player, p.simulation, *view, p.speed}, [&](std::uint32_t tick) {
    if (p.after_tick) p.after_tick(tick);
    if (!p.frames.wants(tick, ticks)) return;
    const platform::PixelSize size = window->framebuffer_size();
    view->draw(p.simulation.world(), size.width, size.height, 1.0);
    p.frames.write(tick, window->read_back_buffer());
  });
}

void play_track_off_screen(const TrackPlayback& p) {
  std::optional<platform::HeadlessContext> context;
  std::unique_ptr<render::View> view;
  if (p.frames.enabled()) {
    context.emplace(platform::HeadlessOptions{p.width, p.height, 24, 8, frame_samples(p.samples), p.gl});
    context->make_current();
    view = p.make_view(context->gl());
  }
  ProgressBar progress(p.what);
  const std::uint32_t ticks = p.player.tick_count();
  while (!p.player.finished()) {
    const std::uint32_t tick = p.player.step();
    if (p.after_tick) p.after_tick(tick);
    if (view && p.frames.wants(tick, ticks)) {
      view->draw(p.simulation.world(), p.width, p.height, 1.0);
      p.frames.write(tick, context->read_pixels());
    }
    progress.update(tick + 1, ticks);
  }
}

bool play_track(const TrackPlayback& p, bool headless, const std::string& title) {
  if (!headless) {
    if (const std::optional<PlaybackTiming> timing = play_track_in_window(p, title)) {
      std::printf("%s: drew %u frames in %.1f s (%.1f frames per second)\n", p.what, timing->frames, timing->seconds,
                  timing->frames_per_second());
      return true;
    }
  }
  play_track_off_screen(p);
  return false;
}

}  // namespace sks::game
