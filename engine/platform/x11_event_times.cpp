#include "engine/platform/x11_event_times.hpp"

#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <dlfcn.h>
#include <poll.h>

#include <algorithm>

namespace sks::platform {

namespace {

struct ScanTarget {
  Window window;
  std::deque<X11EventTimes::Noted>* noted;
};

// Called by Xlib for each queued event with the display locked: it notes and never matches, so
// nothing is taken off the queue.
Bool note_event(Display*, XEvent* event, XPointer target_pointer) {
  const ScanTarget& target = *reinterpret_cast<ScanTarget*>(target_pointer);
  if (event->xany.window != target.window) return False;
  X11EventTimes::Noted n{};
  switch (event->type) {
    case MotionNotify:
      n = {X11EventKind::motion, event->xmotion.x, event->xmotion.y, event->xmotion.x, event->xmotion.y,
           static_cast<std::uint32_t>(event->xmotion.time)};
      break;
    case EnterNotify:  // GLFW reports the position it enters at as a cursor move
      n = {X11EventKind::motion, event->xcrossing.x, event->xcrossing.y, event->xcrossing.x, event->xcrossing.y,
           static_cast<std::uint32_t>(event->xcrossing.time)};
      break;
    case ButtonPress:
    case ButtonRelease:
      n = {event->type == ButtonPress ? X11EventKind::button_press : X11EventKind::button_release,
           static_cast<int>(event->xbutton.button), 0, event->xbutton.x, event->xbutton.y,
           static_cast<std::uint32_t>(event->xbutton.time)};
      break;
    case KeyPress:
    case KeyRelease:
      n = {event->type == KeyPress ? X11EventKind::key_press : X11EventKind::key_release,
           static_cast<int>(event->xkey.keycode), 0, event->xkey.x, event->xkey.y, static_cast<std::uint32_t>(event->xkey.time)};
      break;
    default: return False;
  }
  target.noted->push_back(n);
  return False;
}

struct PropertyTarget {
  Window window;
  Atom atom;
};

Bool is_our_property_change(Display*, XEvent* event, XPointer target_pointer) {
  const PropertyTarget& target = *reinterpret_cast<PropertyTarget*>(target_pointer);
  return event->type == PropertyNotify && event->xproperty.window == target.window && event->xproperty.atom == target.atom
             ? True
             : False;
}

// The server's time now, from the PropertyNotify that an empty append to a property of our own
// window brings back (the ICCCM's way of getting a server timestamp); nothing within half a
// second gives nothing.
std::optional<std::uint32_t> server_time_now(Display* display, Window window) {
  PropertyTarget target{window, XInternAtom(display, "_SKETCHSTAGE_CLOCK", False)};
  XChangeProperty(display, window, target.atom, XA_STRING, 8, PropModeAppend, nullptr, 0);
  XFlush(display);
  for (int waited_ms = 0; waited_ms < 500; waited_ms += 10) {
    XEvent event;
    if (XCheckIfEvent(display, &event, &is_our_property_change, reinterpret_cast<XPointer>(&target)) == True)
      return static_cast<std::uint32_t>(event.xproperty.time);
    pollfd connection{ConnectionNumber(display), POLLIN, 0};
    ::poll(&connection, 1, 10);
  }
  return std::nullopt;
}

}  // namespace

X11EventTimes::X11EventTimes(GLFWwindow* window, Clock now_us) : now_us_(std::move(now_us)) {
  // Looked up rather than linked: a GLFW built for Wayland alone has no X11 functions.
  using DisplayGetter = Display* (*)();
  using WindowGetter = Window (*)(GLFWwindow*);
  const auto get_display = reinterpret_cast<DisplayGetter>(::dlsym(RTLD_DEFAULT, "glfwGetX11Display"));
  const auto get_window = reinterpret_cast<WindowGetter>(::dlsym(RTLD_DEFAULT, "glfwGetX11Window"));
  if (get_display == nullptr || get_window == nullptr || window == nullptr) return;
  Display* display = get_display();
  const Window x_window = display != nullptr ? get_window(window) : 0;
  if (x_window == 0) return;
  const std::uint64_t before = now_us_();
  const std::optional<std::uint32_t> server_ms = server_time_now(display, x_window);
  const std::uint64_t after = now_us_();
  if (!server_ms) return;
  display_ = display;
  window_ = x_window;
  sync_server_ms_ = *server_ms;
  sync_window_us_ = before + (after - before) / 2;
  last_us_ = before;
}

void X11EventTimes::scan() {
  if (display_ == nullptr) return;
  Display* display = static_cast<Display*>(display_);
  ScanTarget target{window_, &noted_};
  XEvent unused;
  XCheckIfEvent(display, &unused, &note_event, reinterpret_cast<XPointer>(&target));
}

std::optional<X11EventStamp> X11EventTimes::take(X11EventKind kind, int detail_a, int detail_b) {
  const auto match = std::find_if(noted_.begin(), noted_.end(), [&](const Noted& n) {
    return n.kind == kind && n.a == detail_a && (kind != X11EventKind::motion || n.b == detail_b);
  });
  if (match == noted_.end()) return std::nullopt;
  const Noted found = *match;
  noted_.erase(noted_.begin(), match + 1);
  return X11EventStamp{to_window_clock(found.server_ms), found.x, found.y};
}

std::uint64_t X11EventTimes::to_window_clock(std::uint32_t server_ms) {
  // Signed difference: the server's 32-bit millisecond clock wraps every 49.7 days.
  const auto since_sync_ms = static_cast<std::int32_t>(server_ms - sync_server_ms_);
  const std::int64_t mapped = static_cast<std::int64_t>(sync_window_us_) + static_cast<std::int64_t>(since_sync_ms) * 1000;
  const std::uint64_t now = now_us_();
  std::uint64_t time_us = mapped < 0 ? 0 : static_cast<std::uint64_t>(mapped);
  if (time_us > now) {
    // An event cannot have happened after now: the exchange at the start was late, so move the
    // mapping back by what it is ahead.
    sync_window_us_ -= std::min(sync_window_us_, time_us - now);
    time_us = now;
  }
  last_us_ = std::max(last_us_, time_us);
  return last_us_;
}

}  // namespace sks::platform
