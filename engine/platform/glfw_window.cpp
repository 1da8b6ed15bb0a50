#include "engine/platform/glfw_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "engine/gfx/readback.hpp"
#include "engine/gfx/software_renderer.hpp"
#include "engine/platform/current_context.hpp"
#include "engine/platform/glfw_input.hpp"
#include "engine/platform/x11_event_times.hpp"

namespace sks::platform {

namespace {

// GLFW reports failures through its error callback only; keep the last description so the
// exception can say what actually went wrong (e.g. "X11: The DISPLAY environment variable is missing").
std::string& last_glfw_error() {
  static std::string description;
  return description;
}

void remember_glfw_error(int code, const char* description) {
  char code_text[32];
  std::snprintf(code_text, sizeof code_text, " (GLFW error 0x%05X)", static_cast<unsigned>(code));
  last_glfw_error() = std::string(description != nullptr ? description : "no description") + code_text;
}

std::runtime_error glfw_error(const std::string& what) {
  const std::string& cause = last_glfw_error();
  return std::runtime_error(what + ": " + (cause.empty() ? std::string("GLFW gave no reason") : cause));
}

// glfwInit/glfwTerminate are process-wide; every open window holds one reference.
int& glfw_users() {
  static int users = 0;
  return users;
}

void acquire_glfw() {
  if (glfw_users() == 0) {
    glfwSetErrorCallback(&remember_glfw_error);
    last_glfw_error().clear();
    if (glfwInit() != GLFW_TRUE) throw glfw_error("cannot start GLFW (is there a display?)");
  }
  ++glfw_users();
}

void release_glfw() {
  if (--glfw_users() == 0) glfwTerminate();
}

// GLFW's mouse buttons as X numbers them.
int x11_button(int glfw_button) {
  switch (glfw_button) {
    case GLFW_MOUSE_BUTTON_LEFT: return 1;
    case GLFW_MOUSE_BUTTON_MIDDLE: return 2;
    case GLFW_MOUSE_BUTTON_RIGHT: return 3;
    default: return glfw_button + 5;  // GLFW_MOUSE_BUTTON_4 is X's button 8
  }
}

// X scrolls with presses of buttons 4 and 5 (up, down) and 6 and 7 (left, right).
int x11_scroll_button(double x_offset, double y_offset) {
  if (y_offset > 0.0) return 4;
  if (y_offset < 0.0) return 5;
  return x_offset > 0.0 ? 6 : 7;
}

void* glfw_proc_address(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

// True when a hidden window's context draws with a software rasterizer: what the real window's
// context will be, on the same display and driver. Probed once a process.
bool software_renderer(const WindowOptions& options);

void set_context_hints(const WindowOptions& options) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_RED_BITS, 8);
  glfwWindowHint(GLFW_GREEN_BITS, 8);
  glfwWindowHint(GLFW_BLUE_BITS, 8);
  glfwWindowHint(GLFW_ALPHA_BITS, 8);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, options.samples > 1 ? options.samples : 0);  // a soft request: fewer where none are offered
}

bool probe_software_renderer(const WindowOptions& options) {
  WindowOptions probe = options;
  probe.visible = false;
  probe.samples = 1;
  set_context_hints(probe);
  GLFWwindow* window = glfwCreateWindow(16, 16, "sketchstage probe", nullptr, nullptr);
  if (window == nullptr) return false;  // the real window will say why it cannot open
  GLFWwindow* previous = glfwGetCurrentContext();
  glfwMakeContextCurrent(window);
  using GetString = const unsigned char* (*)(unsigned int);
  const auto get_string = reinterpret_cast<GetString>(glfwGetProcAddress("glGetString"));
  const unsigned char* text = get_string != nullptr ? get_string(GL_RENDERER) : nullptr;
  const std::string renderer = text != nullptr ? reinterpret_cast<const char*>(text) : "";
  glfwMakeContextCurrent(previous);
  glfwDestroyWindow(window);
  return gfx::is_software_renderer(renderer);
}

bool software_renderer(const WindowOptions& options) {
  static const bool software = probe_software_renderer(options);
  return software;
}

}  // namespace

struct GlfwWindow::State final : ContextHandle {
  GLFWwindow* window = nullptr;
  gl::Api api;
  EventSink sink;
  // An exception must not unwind through GLFW's C frames: the first one a sink throws waits
  // here and poll_events() rethrows it once GLFW has returned.
  std::exception_ptr sink_failure;
  double opened_at = 0.0;
  // The server's time of each event, where there is an X server; else events are stamped when
  // GLFW hands them over.
  std::optional<X11EventTimes> x11_times;
  std::optional<CursorPosition> last_cursor;  // as the last cursor event had it

  static State& of(GLFWwindow* handle) { return *static_cast<State*>(glfwGetWindowUserPointer(handle)); }

  std::uint64_t now_us() const { return elapsed_us(opened_at, glfwGetTime()); }
  WindowExtent extent() const {
    WindowExtent e;
    glfwGetWindowSize(window, &e.width, &e.height);
    return e;
  }
  // Where the pointer was at the last event: a query would give where it is now, which in a
  // burst of queued events is where a later event put it.
  CursorPosition cursor() const {
    if (last_cursor) return *last_cursor;
    CursorPosition c;
    glfwGetCursorPos(window, &c.x, &c.y);
    return c;
  }
  std::uint64_t time_of(X11EventKind kind, int detail) {
    if (x11_times)
      if (const std::optional<X11EventStamp> stamp = x11_times->take(kind, detail)) return stamp->time_us;
    return now_us();
  }
  void emit(const input::InputEvent& event) {
    if (!sink || sink_failure) return;
    try {
      sink(event);
    } catch (...) {
      sink_failure = std::current_exception();
    }
  }
  void emit(const std::optional<input::InputEvent>& event) {
    if (event) emit(*event);
  }
  void install_callbacks();
  void release_current() override { glfwMakeContextCurrent(nullptr); }
};

void GlfwWindow::State::install_callbacks() {
  glfwSetWindowUserPointer(window, this);
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    State& s = of(w);
    std::uint64_t time = s.now_us();
    if (s.x11_times)
      if (const auto stamp = s.x11_times->take(X11EventKind::motion, static_cast<int>(x), static_cast<int>(y))) time = stamp->time_us;
    s.last_cursor = CursorPosition{x, y};
    s.emit(cursor_event({x, y}, s.extent(), time));
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
    State& s = of(w);
    std::uint64_t time = s.now_us();
    CursorPosition at = s.cursor();
    const X11EventKind kind = action == GLFW_PRESS ? X11EventKind::button_press : X11EventKind::button_release;
    if (s.x11_times)
      if (const auto stamp = s.x11_times->take(kind, x11_button(button))) {
        time = stamp->time_us;
        at = CursorPosition{static_cast<double>(stamp->x), static_cast<double>(stamp->y)};
      }
    s.emit(mouse_button_event(button, action, mods, at, s.extent(), time));
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double x_offset, double y_offset) {
    State& s = of(w);
    s.emit(scroll_event(x_offset, y_offset, s.time_of(X11EventKind::button_press, x11_scroll_button(x_offset, y_offset))));
  });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
    State& s = of(w);
    const X11EventKind kind = action == GLFW_RELEASE ? X11EventKind::key_release : X11EventKind::key_press;
    // On X11, GLFW's scancode is the X keycode.
    s.emit(key_event(key, action, mods, s.time_of(kind, scancode)));
  });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int width, int height) {
    State& s = of(w);
    s.emit(resize_event(width, height, s.now_us()));
  });
  glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int focused) {
    State& s = of(w);
    s.emit(focus_event(focused == GLFW_TRUE, s.now_us()));
  });
  glfwSetWindowCloseCallback(window, [](GLFWwindow* w) {
    State& s = of(w);
    s.emit(close_event(s.now_us()));
  });
}

GlfwWindow::GlfwWindow(const WindowOptions& options) : state_(std::make_unique<State>()) {
  if (options.width <= 0 || options.height <= 0)
    throw std::runtime_error("cannot open a window of " + std::to_string(options.width) + "x" +
                             std::to_string(options.height));
  acquire_glfw();
  WindowOptions chosen = options;
  if (chosen.samples > 1 && !chosen.samples_on_software_renderer && software_renderer(chosen)) chosen.samples = 1;
  set_context_hints(chosen);
  last_glfw_error().clear();
  state_->window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (state_->window == nullptr) {
    release_glfw();
    throw glfw_error("cannot open a " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                     " window with an OpenGL 3.3 core context");
  }
  try {
    make_current();
    glfwSwapInterval(options.vsync ? 1 : 0);
    state_->api = gl::load(&glfw_proc_address);
  } catch (...) {
    forget_context(*state_);
    glfwDestroyWindow(state_->window);
    release_glfw();
    throw;
  }
  state_->opened_at = glfwGetTime();
  state_->x11_times.emplace(state_->window, [state = state_.get()] { return state->now_us(); });
  if (!state_->x11_times->available()) state_->x11_times.reset();
  state_->install_callbacks();
}

GlfwWindow::~GlfwWindow() {
  forget_context(*state_);
  glfwDestroyWindow(state_->window);
  release_glfw();
}

void GlfwWindow::set_event_sink(EventSink sink) { state_->sink = std::move(sink); }
void GlfwWindow::poll_events() {
  if (state_->x11_times) state_->x11_times->scan();
  glfwPollEvents();
  if (state_->x11_times) state_->x11_times->forget();
  if (state_->sink_failure) std::rethrow_exception(std::exchange(state_->sink_failure, nullptr));
}

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(state_->window) == GLFW_TRUE; }
void GlfwWindow::set_should_close(bool close) { glfwSetWindowShouldClose(state_->window, close ? GLFW_TRUE : GLFW_FALSE); }

void GlfwWindow::make_current() {
  release_other_context(*state_);
  glfwMakeContextCurrent(state_->window);
  record_current_context(*state_, state_->api);
}

void GlfwWindow::swap_buffers() { glfwSwapBuffers(state_->window); }
const gl::Api& GlfwWindow::gl() const { return state_->api; }

PixelSize GlfwWindow::framebuffer_size() const {
  PixelSize size;
  glfwGetFramebufferSize(state_->window, &size.width, &size.height);
  return size;
}

PixelSize GlfwWindow::window_size() const {
  PixelSize size;
  glfwGetWindowSize(state_->window, &size.width, &size.height);
  return size;
}

void GlfwWindow::request_size(int width, int height) { glfwSetWindowSize(state_->window, width, height); }

void GlfwWindow::set_title(const std::string& title) { glfwSetWindowTitle(state_->window, title.c_str()); }

gfx::Rgba8Image GlfwWindow::read_back_buffer() const {
  if (!is_current_context(*state_))
    throw std::logic_error("GlfwWindow: reading pixels needs the window's context current; call make_current() first");
  const PixelSize size = framebuffer_size();
  return gfx::read_framebuffer_rgba8(state_->api, size.width, size.height, GL_BACK);
}

std::uint64_t GlfwWindow::time_us() const { return state_->now_us(); }

}  // namespace sks::platform
