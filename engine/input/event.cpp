#include "engine/input/event.hpp"

namespace sks::input {

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::none: return "none";
    case EventKind::pen_down: return "pen down";
    case EventKind::pen_move: return "pen move";
    case EventKind::pen_up: return "pen up";
    case EventKind::pen_hover: return "pen hover";
    case EventKind::pen_leave: return "pen leave";
    case EventKind::mouse_down: return "mouse down";
    case EventKind::mouse_up: return "mouse up";
    case EventKind::mouse_move: return "mouse move";
    case EventKind::scroll: return "scroll";
    case EventKind::key_down: return "key down";
    case EventKind::key_up: return "key up";
    case EventKind::window_resize: return "window resize";
    case EventKind::window_focus: return "window focus";
    case EventKind::window_blur: return "window blur";
    case EventKind::window_close: return "window close";
    case EventKind::count_: break;
  }
  return "invalid";
}

}  // namespace sks::input
