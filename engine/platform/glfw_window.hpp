#pragma once
// A desktop window with an OpenGL 3.3+ core, forward-compatible, double-buffered context (GLFW).
// Its callbacks become input::InputEvent values handed to an event sink during poll_events().
// GLFW wants all of this on the main thread.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "engine/gfx/gl.hpp"
#include "engine/gfx/image.hpp"
#include "engine/input/event.hpp"

namespace sks::platform {

struct WindowOptions {
  std::string title = "sketchstage";
  int width = 1280;  // screen coordinates
  int height = 720;
  bool vsync = true;
  bool visible = true;
  int samples = 4;  // multisampled anti-aliasing, samples a pixel; 1: off
  // False: on a software renderer (llvmpipe), whose frame rate 4 samples halve, the window gets
  // one sample a pixel; true when the user asked for the samples.
  bool samples_on_software_renderer = false;
};

struct PixelSize {
  int width = 0;
  int height = 0;
};

class GlfwWindow {
 public:
  using EventSink = std::function<void(const input::InputEvent&)>;

  // Opens the window, makes its context current and loads its GL table. Throws
  // std::runtime_error with GLFW's own description when GLFW cannot start (no display, say) or
  // the window or context cannot be created.
  explicit GlfwWindow(const WindowOptions& options = {});
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  // Events go to `sink` from inside poll_events(); with no sink they are dropped. If the sink
  // throws, the rest of that poll's events are dropped and poll_events() rethrows.
  void set_event_sink(EventSink sink);
  void poll_events();

  bool should_close() const;
  void set_should_close(bool close);

  void make_current();
  void swap_buffers();
  const gl::Api& gl() const;

  PixelSize framebuffer_size() const;  // pixels
  PixelSize window_size() const;       // screen coordinates
  // Asks the window system for a new size; the window_resize event comes from a later poll.
  void request_size(int width, int height);
  // What the title bar says (UTF-8).
  void set_title(const std::string& title);

  // Top-down RGBA8 of the frame just drawn, i.e. of what the next swap_buffers() will show: read
  // it after drawing and before swapping (after a swap the back buffer is undefined). The
  // context must be current. There is deliberately no front-buffer read: once shown, pixels
  // belong to the window system (an obscured or composited window has none to give, and Mesa's
  // software GLX, as under Xvfb, keeps no readable front copy at all: it reads as zeros).
  gfx::Rgba8Image read_back_buffer() const;

  // Microseconds since the window opened, on GLFW's clock: the time stamp its events carry.
  std::uint64_t time_us() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sks::platform
