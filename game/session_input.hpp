#pragma once
// Opens what `replay`, `verify`, `record` and `hash` are given: a journal (by its magic bytes),
// a pen capture (hid-recorder text, docs/hid.md) or a text input script.

#include <optional>
#include <string>

#include "engine/hid/capture_track.hpp"
#include "engine/input/input_track.hpp"
#include "engine/input/session_length.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/sim/simulation.hpp"

namespace sks::game {

struct SessionInput {
  std::string path;
  input::InputTrack track;
  std::optional<journal::JournalContents> journal;  // set when the file is a journal
  std::uint64_t seed = 0;
  std::optional<hid::CaptureTrackSummary> capture;  // set when the file is a pen capture
};

// Throws std::runtime_error with a message naming the file and the fault (a file of another kind,
// a scene or an image, is named for what it is; a script or capture that implies a session past
// `longest`, or a script with nothing to play). A damaged journal is not an error here: its
// complete chunks are used and `journal->damage` says what was lost.
SessionInput load_session_input(const std::string& path, const input::SessionLength& longest = {});

// A pen capture as a drawing session's input: its reports decoded and mapped with `settings`
// (engine/hid/capture_track.hpp). Throws std::runtime_error naming the file, for a file that is
// not a capture too.
SessionInput load_capture_input(const std::string& path, const hid::PenMappingSettings& settings = {},
                                const input::SessionLength& longest = {});

// A fresh simulation of the kind the input was recorded in: a drawing session, or a studio
// session from the document it started with (scripts are drawing sessions; `sketchstage studio
// --script` runs studio scripts). Throws std::runtime_error naming the file for a mode this build
// does not know or a starting document that is missing or changed.
Simulation make_session_simulation(const SessionInput& input);

}  // namespace sks::game
