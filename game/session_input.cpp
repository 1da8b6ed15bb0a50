#include "game/session_input.hpp"

#include <stdexcept>
#include <string_view>

#include "engine/core/atomic_file.hpp"
#include "engine/input/script.hpp"
#include "game/presentation_session.hpp"
#include "game/session.hpp"
#include "game/studio_session.hpp"
#include "game/studio_start.hpp"

namespace sks::game {

SessionInput load_session_input(const std::string& path) {
  SessionInput input;
  input.path = path;
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  if (journal::looks_like_journal(bytes)) {
    input.journal = journal::read_journal(bytes, path);
    input.track = input.journal->to_track();
    input.seed = input.journal->header.seed;
    return input;
  }
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  input.track = input::parse_script(text, path, tick_rate);
  return input;
}

Simulation make_session_simulation(const SessionInput& input) {
  if (!input.journal || input.journal->header.mode == "draw") return make_drawing_simulation(input.seed);
  const journal::JournalHeader& header = input.journal->header;
  if (header.mode == studio_mode) return make_studio_simulation(input.seed, studio_start_skeleton(header, input.path));
  if (header.mode == presentation_mode) return presentation_simulation_for(header, input.path);
  throw std::runtime_error(input.path + ": recorded in mode '" + header.mode + "', which this build of sketchstage does not know");
}

}  // namespace sks::game
