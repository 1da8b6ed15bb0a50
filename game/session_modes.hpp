#pragma once
// Every kind of session in one table (docs/architecture.md): its name in journals, what messages
// call it, the view it is drawn with, how a fresh simulation of it starts from a journal's header,
// and how a script written from its journal is played again. Each row's simulation lists its own
// components and systems in tick order (game/draw/drawing_session.cpp, game/studio/studio_session.cpp,
// game/presentation/presentation_session.cpp).
// Replay, verify, hash, recovery and the script writer look a mode up here; adding a mode is a row.

#include <span>
#include <string>

#include "engine/journal/journal_format.hpp"
#include "engine/sim/simulation.hpp"

namespace sks::game {

// What a session is drawn with (game/session_view.hpp makes it): the canvas (strokes, the studio's
// contour and overlays) or the 3D site.
enum class SessionView { canvas, site };

struct SessionMode {
  const char* name;  // the journal header's mode
  const char* kind;  // "studio": what messages call it ("not a studio one")
  SessionView view;
  // A fresh simulation as the journal at `journal_path` started: its seed, and the document or
  // scene it names (throws std::runtime_error naming the journal when that is missing or changed).
  Simulation (*start)(const journal::JournalHeader& header, const std::string& journal_path);
  // The command that plays `script`, written from the journal at `journal_path`, again.
  std::string (*replay_command)(const journal::JournalHeader& header, const std::string& journal_path, const std::string& script);
};

std::span<const SessionMode> session_modes();

// The mode named `name` (a journal header's); throws std::runtime_error naming `path` for a mode
// this build does not know.
const SessionMode& session_mode(const std::string& name, const std::string& path);

}  // namespace sks::game
