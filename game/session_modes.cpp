#include "game/session_modes.hpp"

#include <array>
#include <stdexcept>

#include "game/presentation/presentation_session.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/studio/studio_session.hpp"
#include "game/studio/studio_start.hpp"

namespace sks::game {

namespace {

Simulation start_drawing(const journal::JournalHeader& header, const std::string&) { return make_drawing_simulation(header.seed); }

Simulation start_studio(const journal::JournalHeader& header, const std::string& journal_path) {
  return make_studio_simulation(header.seed, studio_start_skeleton(header, journal_path));
}

std::string replay_drawing(const journal::JournalHeader&, const std::string&, const std::string& script) {
  return "sketchstage replay " + script;
}

std::string replay_studio(const journal::JournalHeader&, const std::string& journal_path, const std::string& script) {
  return "sketchstage studio " + start_document_path(journal_path).string() + " --script " + script;
}

std::string replay_presentation(const journal::JournalHeader& header, const std::string&, const std::string& script) {
  return "sketchstage present " + header.scene + " --script " + script + " --headless";
}

constexpr std::array modes = {
    SessionMode{drawing_mode, "drawing", SessionView::canvas, start_drawing, replay_drawing},
    SessionMode{studio_mode, "studio", SessionView::canvas, start_studio, replay_studio},
    SessionMode{presentation_mode, "presentation", SessionView::site, presentation_simulation_for, replay_presentation},
};

}  // namespace

std::span<const SessionMode> session_modes() { return modes; }

const SessionMode& session_mode(const std::string& name, const std::string& path) {
  for (const SessionMode& mode : modes)
    if (name == mode.name) return mode;
  throw std::runtime_error(path + ": recorded in mode '" + name + "', which this build of sketchstage does not know");
}

}  // namespace sks::game
