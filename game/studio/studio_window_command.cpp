#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <unistd.h>

#include "engine/core/atomic_file.hpp"
#include "engine/input/input_gate.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/platform/glfw_window.hpp"
#include "game/anti_aliasing.hpp"
#include "game/commands/commands.hpp"
#include "game/live_loop.hpp"
#include "game/session_recovery.hpp"
#include "game/studio/studio_session.hpp"
#include "game/studio/studio_start.hpp"
#include "game/unfinished_sessions.hpp"
#include "game/user_data.hpp"
#include "game/window_help.hpp"
#include "game/window_saves.hpp"
#include "systems/studio/contour_document.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {

namespace {

// The newest studio session that ended without closing, if the user wants it back. Asked on a
// terminal; otherwise (a launcher, a script) the way to recover is printed and a new session starts.
std::optional<std::filesystem::path> offer_recovery() {
  const std::vector<std::filesystem::path> unfinished = find_unfinished_sessions(sessions_folder());
  if (unfinished.empty()) return std::nullopt;
  const std::filesystem::path& newest = unfinished.front();
  if (::isatty(STDIN_FILENO) == 0) {
    std::fprintf(stderr, "%s: a studio session that ended without closing; to recover it: sketchstage studio --recover %s\n",
                 newest.c_str(), newest.c_str());
    return std::nullopt;
  }
  std::fprintf(stderr, "The studio session in %s ended without closing. Recover it? [Y/n] ", newest.c_str());
  std::string answer;
  std::getline(std::cin, answer);
  if (answer.empty() || answer[0] == 'y' || answer[0] == 'Y') return newest;
  dismiss_unfinished_session(newest);
  std::fprintf(stderr, "not recovered; the journal stays in %s\n", newest.c_str());
  return std::nullopt;
}

// Where Ctrl+S writes: the document opened or named, or a new file beside the sessions.
std::filesystem::path save_target(const StudioOptions& options) {
  if (options.save_path) return *options.save_path;
  if (options.document_path) return *options.document_path;
  std::filesystem::path target = new_session_path("shape");
  target.replace_extension(".json");
  return target;
}

// A failed save (a full disk, a folder gone) is reported and the session goes on: its journal
// still holds everything.
// What a save keeps that the user made: the skeleton (the contour follows from it, and is not
// there yet before the first tick).
std::string skeleton_state(const ecs::World& world) {
  contour::ContourDocument skeleton_only = current_document(world);
  skeleton_only.contour = Contour{};
  return contour::document_to_json(skeleton_only);
}

// A session's journal, new or continued from a recovered one.
struct StudioJournal {
  std::filesystem::path path;
  std::optional<journal::JournalWriter> writer;
  std::optional<RecoveredSession> recovered;
  std::optional<Simulation> fresh;

  Simulation& simulation() { return recovered ? recovered->simulation : *fresh; }
};

void open_journal(StudioJournal& j, const StudioOptions& options, const std::optional<std::filesystem::path>& recover_from) {
  if (recover_from) {
    j.recovered.emplace(recover_on_terminal(recover_studio, *recover_from));
    j.path = copy_for_continuing(*recover_from, j.recovered->intact_bytes);
    j.writer.emplace(j.path, journal::ContinuedJournal{j.recovered->ticks});
    return;
  }
  std::optional<Skeleton> opened;
  if (options.document_path && std::filesystem::exists(*options.document_path))
    opened = contour::open_document(*options.document_path).skeleton;
  j.path = options.record_path ? std::filesystem::path(*options.record_path) : new_session_path("studio");
  j.writer.emplace(j.path, make_studio_header("live", j.path, opened));
  j.fresh.emplace(opened ? make_studio_simulation(0, *opened) : make_studio_simulation(0));
}

// No window, no session: a new journal (and its document copy) or a recovery's copy is not left
// behind, and a session to recover stays offered.
void discard_journal(StudioJournal& j) {
  j.writer->close();
  std::error_code ignored;
  std::filesystem::remove(j.path, ignored);
  if (!j.recovered) std::filesystem::remove(start_document_path(j.path), ignored);
}

}  // namespace

int run_studio_window(const StudioOptions& options) {
  const std::optional<std::filesystem::path> recover_from =
      options.recover_path ? std::optional<std::filesystem::path>(*options.recover_path) : offer_recovery();
  StudioJournal journal;
  open_journal(journal, options, recover_from);
  const OpenSessionMarker marker(journal.path);
  platform::WindowOptions window_options;
  window_options.title = "sketchstage studio (Ctrl+S save, Ctrl+Z undo, D skeleton, W codons)";
  set_window_samples(window_options, options.msaa);
  std::optional<platform::GlfwWindow> window;
  try {
    window.emplace(window_options);
  } catch (...) {
    discard_journal(journal);
    throw;
  }
  if (recover_from) dismiss_unfinished_session(*recover_from);
  window->make_current();
  render::StrokeRenderer renderer(window->gl());
  input::InputGate gate;
  gate.attach_recorder(&*journal.writer);
  std::fprintf(stderr, "recording to %s\n", journal.path.c_str());
  const std::filesystem::path target = save_target(options);
  Simulation& simulation = journal.simulation();
  WindowNotices notices;
  LiveSession session{*window, gate, *journal.writer, simulation, renderer};
  session.notices = &notices;
  session.frame_delay_ms = options.frame_delay_ms;
  session.help = studio_help();
  WindowSaves saves(target,
                    {[&](const std::filesystem::path& to) { contour::save_document(current_document(simulation.world()), to.string()); },
                     [&] { return skeleton_state(simulation.world()); }, [](const std::filesystem::path& to) { check_can_save(to); }},
                    notices);
  run_live_loop(session, [&](std::uint32_t, std::span<const input::InputEvent> events) {
    for (const input::InputEvent& e : events)
      if (is_save_key(e)) saves.save();
  });
  journal.writer->close();
  saves.keep_unsaved(unsaved_path(journal.path, ".json"), "studio");
  std::printf("studio: recorded %u ticks to %s (replay: sketchstage replay %s)\n", journal.writer->ticks_written(),
              journal.path.c_str(), journal.path.c_str());
  return 0;
}

}  // namespace sks::game
