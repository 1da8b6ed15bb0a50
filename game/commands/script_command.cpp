// `sketchstage script JOURNAL [--out FILE]`: a journal's events as an input script that replays to
// the same state hash at every tick, so that a session recorded live (a stroke that was not
// recognised, say) becomes a test a person can read and edit.

#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>

#include "engine/core/atomic_file.hpp"
#include "engine/input/script_writer.hpp"
#include "game/commands/commands.hpp"
#include "game/session_input.hpp"
#include "game/session_modes.hpp"

namespace sks::game {

int run_script(const ScriptOptions& options) {
  const SessionInput input = load_session_input(options.journal_path);
  if (!input.journal) {
    if (input.capture) throw std::runtime_error(options.journal_path + ": a pen capture, not a journal (sketchstage record --hid makes one)");
    throw std::runtime_error(options.journal_path + ": already an input script, not a journal");
  }
  const journal::JournalHeader& header = input.journal->header;
  const std::string script_name = options.out_path ? *options.out_path : "SCRIPT";
  std::string comment = "written by sketchstage " SKETCHSTAGE_VERSION " from " + options.journal_path + " (" + header.mode + " session, " +
                        std::to_string(input.track.tick_count) + " ticks)\n";
  if (!header.scene.empty()) comment += "started from " + header.scene + "\n";
  comment += "play it: " + session_mode(header.mode, options.journal_path).replay_command(header, options.journal_path, script_name);
  const std::string text = input::write_script(input.track, comment, header.tick_rate);
  if (input.journal->damage)
    std::fprintf(stderr, "warning: %s\n", journal::describe_damage(*input.journal, options.journal_path).c_str());
  if (!options.out_path) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return 0;
  }
  write_file_atomically(*options.out_path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  std::printf("script: %zu events over %u ticks written to %s\n", input.track.events.size(), input.track.tick_count,
              options.out_path->c_str());
  return 0;
}

}  // namespace sks::game
