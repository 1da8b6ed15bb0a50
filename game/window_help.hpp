#pragma once
// What H (or F1) shows in each session window: its keys and gestures, a line each, in the words
// of the README.

#include <string>
#include <vector>

namespace sks::game {

inline std::vector<std::string> drawing_help() {
  return {"pen or mouse: draw; width follows the pressure",
          "eraser end of the pen: wipe out the strokes it touches",
          "Ctrl+Z undo   Ctrl+Shift+Z or Ctrl+Y redo",
          "close the window or Ctrl+C in the terminal: end, the journal is kept",
          "H or F1: hide this help"};
}

inline std::vector<std::string> studio_help() {
  return {"stroke from inside the shape (blue): grow a branch along it",
          "stroke from the outline (orange): bend the part under the pen; Escape cancels",
          "stroke from outside (red): carve; start close to the outline for a fine cut",
          "Ctrl+Z undo   Ctrl+Shift+Z or Ctrl+Y redo   Ctrl+S save",
          "D skeleton   W curvature codons   H or F1: hide this help"};
}

inline std::vector<std::string> presentation_help() {
  return {"tap a building or draw a loop around it: select; Escape: nothing selected",
          "selected: up / down stretch and shrink, left / right bend, circles twist",
          "I: inflation mode: a stroke from inside across the outline inflates, from outside deflates",
          "> and < chevrons, or the Right and Left keys: next and previous viewpoint",
          "L: automatic layout   Ctrl+Z undo   Ctrl+Shift+Z redo   Ctrl+S save",
          "B: design a building on the ground as in the studio (R: a round tower); B raises it, Escape drops it",
          "T / Shift+T: the sun an hour later / earlier (a site that says where it stands)",
          "V: the next drawing style: shaded, outlined, sketch",
          "H or F1: hide this help"};
}

}  // namespace sks::game
