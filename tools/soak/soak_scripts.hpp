#pragma once
// The long-session scripts: `minutes` of continuous work at 60 ticks per second, as input script
// text (docs/input-script.md). Drawing: strokes of varying pressure over the canvas, taken back
// with Ctrl+Z in batches and drawn again, with eraser passes. Presenting (the demo site): select a
// building, stretch it, twist it, undo, walk to the next viewpoint, round and round. Both keep
// the document's size steady, so memory that grows is memory the engine leaks or hoards.

#include <string>

namespace sks::soak {

std::string drawing_script(int minutes);
std::string presentation_script(int minutes);

}  // namespace sks::soak
