#include "game/session_input.hpp"

#include <string_view>

#include "engine/core/atomic_file.hpp"
#include "engine/input/script.hpp"
#include "game/session.hpp"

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

}  // namespace sks::game
