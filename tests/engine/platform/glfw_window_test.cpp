// Runs under Xvfb (see CMakeLists.txt): a real window, a real GLX context.

#include "engine/platform/glfw_window.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "engine/gfx/gl.hpp"
#include "engine/input/quantize.hpp"
#include "engine/platform/glfw_input.hpp"
#include "engine/platform/headless_context.hpp"

namespace sks::platform {
namespace {

constexpr float unit(int byte) { return static_cast<float>(byte) / 255.0f; }

// The window, or a skip that says why there is none (no X server: xvfb-run was not found).
std::unique_ptr<GlfwWindow> open_window_or_skip(std::string& why) {
  try {
    return std::make_unique<GlfwWindow>(WindowOptions{"sketchstage window test", 1280, 720, false, true});
  } catch (const std::runtime_error& error) {
    if (std::getenv("DISPLAY") != nullptr) throw;  // a display is there, so the failure is real
    why = std::string("no display to open a window on (run through ctest, which uses xvfb-run): ") + error.what();
    return nullptr;
  }
}

#define OPEN_WINDOW_OR_SKIP(name)                          \
  std::string skip_reason;                                 \
  std::unique_ptr<GlfwWindow> name = open_window_or_skip(skip_reason); \
  if (!name) GTEST_SKIP() << skip_reason

bool all_pixels_are(const gfx::Rgba8Image& image, int x0, int y0, int x1, int y1, std::uint8_t r, std::uint8_t g,
                    std::uint8_t b) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[0] != r || p[1] != g || p[2] != b) {
        ADD_FAILURE() << "pixel " << x << "," << y << " is " << int{p[0]} << "," << int{p[1]} << "," << int{p[2]};
        return false;
      }
    }
  return true;
}

TEST(GlfwWindow, OpensA1280x720CoreContext) {
  OPEN_WINDOW_OR_SKIP(window);
  const PixelSize framebuffer = window->framebuffer_size();
  EXPECT_EQ(framebuffer.width, 1280);
  EXPECT_EQ(framebuffer.height, 720);
  GLint major = 0;
  GLint minor = 0;
  GLint profile = 0;
  window->gl().GetIntegerv(GL_MAJOR_VERSION, &major);
  window->gl().GetIntegerv(GL_MINOR_VERSION, &minor);
  window->gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33);
  EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0);
  EXPECT_FALSE(window->should_close());
}

// Four samples a pixel halve llvmpipe's frame rate, so a window on a software renderer gets one
// unless its samples were asked for; on a GPU it gets the four.
TEST(GlfwWindow, ASoftwareRendererGetsSamplesOnlyWhenAskedFor) {
  OPEN_WINDOW_OR_SKIP(probe);
  const std::string renderer = reinterpret_cast<const char*>(probe->gl().GetString(GL_RENDERER));
  probe.reset();
  const bool software = renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
  const auto samples_of = [](bool asked) {
    WindowOptions options{"sketchstage samples test", 320, 180, false, false};
    options.samples = 4;
    options.samples_on_software_renderer = asked;
    GlfwWindow window(options);
    GLint samples = 0;
    window.gl().GetIntegerv(GL_SAMPLES, &samples);
    return samples;
  };
  const GLint by_default = samples_of(false), asked = samples_of(true);
  if (software) {
    EXPECT_LE(by_default, 1) << renderer;
  } else {
    EXPECT_EQ(by_default, asked) << renderer;
  }
  EXPECT_GE(asked, by_default) << renderer << ": asked for, the samples are there where the display offers them";
}

TEST(GlfwWindow, ClearSwapAndReadBack) {
  OPEN_WINDOW_OR_SKIP(window);
  const gl::Api& gl = window->gl();
  gl.ClearColor(unit(51), unit(153), unit(102), 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  const gfx::Rgba8Image back = window->read_back_buffer();
  ASSERT_EQ(back.width, 1280);
  ASSERT_EQ(back.height, 720);
  EXPECT_TRUE(all_pixels_are(back, 0, 0, 1280, 720, 51, 153, 102));
  window->swap_buffers();
  window->poll_events();
  // The next frame, as a render loop draws it.
  gl.ClearColor(unit(204), unit(0), unit(255), 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_TRUE(all_pixels_are(window->read_back_buffer(), 0, 0, 1280, 720, 204, 0, 255));
  window->swap_buffers();
}

TEST(GlfwWindow, ReadBackIsTopDown) {
  OPEN_WINDOW_OR_SKIP(window);
  const gl::Api& gl = window->gl();
  gl.ClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(0, 360, 1280, 360);  // GL's rows count from the bottom: the top half
  gl.ClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Disable(GL_SCISSOR_TEST);
  const gfx::Rgba8Image image = window->read_back_buffer();
  EXPECT_TRUE(all_pixels_are(image, 0, 0, 1280, 360, 255, 0, 0));
  EXPECT_TRUE(all_pixels_are(image, 0, 360, 1280, 720, 0, 0, 255));
}

TEST(GlfwWindow, CursorPositionsMapThroughTheWindowsOwnSize) {
  OPEN_WINDOW_OR_SKIP(window);
  const PixelSize size = window->window_size();
  const WindowExtent extent{size.width, size.height};
  const input::InputEvent centre = cursor_event({size.width / 2.0, size.height / 2.0}, extent, window->time_us());
  EXPECT_EQ(centre.x, input::quantize_position(640.0));
  EXPECT_EQ(centre.y, input::quantize_position(360.0));
  const input::InputEvent corner = cursor_event({double(size.width), double(size.height)}, extent, 0);
  EXPECT_EQ(corner.x, input::quantize_position(1280.0));
  EXPECT_EQ(corner.y, input::quantize_position(720.0));
}

// Polls until an event of `kind` arrives, for at most two seconds (Xvfb answers at once).
std::optional<input::InputEvent> poll_for(GlfwWindow& window, input::EventKind kind) {
  std::optional<input::InputEvent> found;
  window.set_event_sink([&found, kind](const input::InputEvent& event) {
    if (event.kind == kind && !found) found = event;
  });
  for (int i = 0; i < 200 && !found; ++i) {
    window.poll_events();
    if (!found) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  window.set_event_sink({});
  return found;
}

TEST(GlfwWindow, ResizingDeliversAWindowResizeEvent) {
  OPEN_WINDOW_OR_SKIP(window);
  window->request_size(640, 360);
  const std::optional<input::InputEvent> resized = poll_for(*window, input::EventKind::window_resize);
  ASSERT_TRUE(resized.has_value()) << "no window_resize event within two seconds";
  EXPECT_EQ(resized->x, 640);
  EXPECT_EQ(resized->y, 360);
  EXPECT_EQ(resized->tick, 0u);
  EXPECT_LE(resized->time_us, window->time_us());
  EXPECT_EQ(window->framebuffer_size().width, 640);
  EXPECT_EQ(window->framebuffer_size().height, 360);
  // Cursor positions now scale by two to reach canvas pixels.
  const PixelSize size = window->window_size();
  const input::InputEvent centre = cursor_event({160.0, 90.0}, {size.width, size.height}, 0);
  EXPECT_EQ(centre.x, input::quantize_position(320.0));
  EXPECT_EQ(centre.y, input::quantize_position(180.0));
}

TEST(GlfwWindow, ASinkThatThrowsFailsThePollNotTheProcess) {
  OPEN_WINDOW_OR_SKIP(window);
  window->set_event_sink([](const input::InputEvent&) { throw std::runtime_error("sink refused the event"); });
  window->request_size(800, 450);
  bool rethrown = false;
  for (int i = 0; i < 200 && !rethrown; ++i) {
    try {
      window->poll_events();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    } catch (const std::runtime_error& error) {
      rethrown = std::string(error.what()) == "sink refused the event";
    }
  }
  EXPECT_TRUE(rethrown);
  window->set_event_sink({});
  EXPECT_NO_THROW(window->poll_events());
}

TEST(GlfwWindow, ClockStartsAtTheOpening) {
  OPEN_WINDOW_OR_SKIP(window);
  const std::uint64_t first = window->time_us();
  EXPECT_LT(first, 10'000'000u);
  EXPECT_GE(window->time_us(), first);
}

// The game holds a window and renders headless frames in the same process: each context keeps
// its own GL table, and switching between them draws into the right one.
TEST(GlfwWindow, LivesBesideAHeadlessContext) {
  HeadlessContext headless({32, 16});
  headless.gl().ClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  headless.gl().Clear(GL_COLOR_BUFFER_BIT);

  OPEN_WINDOW_OR_SKIP(window);
  EXPECT_EQ(&gl::current(), &window->gl());
  window->gl().ClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  window->gl().Clear(GL_COLOR_BUFFER_BIT);

  headless.make_current();
  EXPECT_TRUE(all_pixels_are(headless.read_pixels(), 0, 0, 32, 16, 255, 0, 0));
  window->make_current();
  EXPECT_TRUE(all_pixels_are(window->read_back_buffer(), 0, 0, 1280, 720, 0, 255, 0));
  headless.make_current();
  headless.gl().ClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  headless.gl().Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_TRUE(all_pixels_are(headless.read_pixels(), 0, 0, 32, 16, 0, 0, 255));
  window->make_current();
  EXPECT_TRUE(all_pixels_are(window->read_back_buffer(), 0, 0, 1280, 720, 0, 255, 0));
}

TEST(GlfwWindow, AHeadlessContextCanComeAndGoWhileTheWindowIsCurrent) {
  OPEN_WINDOW_OR_SKIP(window);
  for (int round = 0; round < 2; ++round) {
    {
      HeadlessContext headless({16, 16});
      headless.gl().ClearColor(1.0f, 1.0f, 0.0f, 1.0f);
      headless.gl().Clear(GL_COLOR_BUFFER_BIT);
      EXPECT_TRUE(all_pixels_are(headless.read_pixels(), 0, 0, 16, 16, 255, 255, 0));
      window->make_current();
    }  // destroyed while the window's context is current
    window->gl().ClearColor(0.0f, unit(51), unit(255), 1.0f);
    window->gl().Clear(GL_COLOR_BUFFER_BIT);
    EXPECT_TRUE(all_pixels_are(window->read_back_buffer(), 0, 0, 1280, 720, 0, 51, 255));
    window->swap_buffers();
  }
}

}  // namespace
}  // namespace sks::platform
