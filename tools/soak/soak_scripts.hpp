#pragma once
// The long-session scripts: `minutes` of continuous work at 60 ticks per second, as input script
// text (docs/input-script.md). Drawing: strokes of varying pressure over the canvas, wiped out by
// an eraser pass that is undone and redone (and now and then more undo and redo), so the erased
// strokes pile up behind the undo history until its bound lets them go. Presenting (the demo
// site): select a building, stretch it, twist it, undo, walk to the next viewpoint, round and
// round. Both keep the document's size bounded, so memory that grows past the history's bound is
// memory the engine leaks or hoards, and a tick that grows slower is work that grows with the
// session.

#include <string>

namespace sks::soak {

std::string drawing_script(int minutes);
std::string presentation_script(int minutes);

}  // namespace sks::soak
