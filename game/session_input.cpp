#include "game/session_input.hpp"

#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "engine/core/atomic_file.hpp"
#include "engine/hid/recording.hpp"
#include "engine/input/script.hpp"
#include "game/file_kind.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/session_modes.hpp"

namespace sks::game {

namespace {

SessionInput capture_input(std::string_view text, const std::string& path, const hid::PenMappingSettings& settings,
                           const input::SessionLength& longest) {
  SessionInput input;
  input.path = path;
  hid::CaptureTrackSummary summary;
  input.track = hid::capture_track(hid::parse_recording(text, path), settings, tick_rate, path, &summary, longest);
  input.capture = summary;
  return input;
}

std::string_view as_text(const std::vector<std::uint8_t>& bytes) {
  return std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

// A file named .ssrec is read as a journal whatever its first bytes, so that a journal with a
// damaged magic is refused as a journal (at byte 0), not parsed as a script of binary words.
bool named_as_journal(const std::string& path) { return std::filesystem::path(path).extension() == ".ssrec"; }

}  // namespace

SessionInput load_capture_input(const std::string& path, const hid::PenMappingSettings& settings,
                                const input::SessionLength& longest) {
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  if (!hid::looks_like_recording(as_text(bytes))) {
    const std::size_t line = hid::first_content_line(as_text(bytes)).number;
    if (line == 0) throw std::runtime_error(path + ": holds nothing, not a pen capture (hid-recorder text: N:, I:, R:, E: lines)");
    throw std::runtime_error(path + ":" + std::to_string(line) +
                             ": not a pen capture (hid-recorder text: N:, I:, R:, E: lines; this line is none of them)");
  }
  return capture_input(as_text(bytes), path, settings, longest);
}

SessionInput load_session_input(const std::string& path, const input::SessionLength& longest) {
  SessionInput input;
  input.path = path;
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  if (journal::looks_like_journal(bytes) || named_as_journal(path)) {
    input.journal = journal::read_journal(bytes, path);
    input.track = input.journal->to_track();
    input.seed = input.journal->header.seed;
    return input;
  }
  const std::string_view text = as_text(bytes);
  if (hid::looks_like_recording(text)) return capture_input(text, path, {}, longest);
  if (const std::string kind = other_file_kind(bytes); !kind.empty())
    throw std::runtime_error(path + ": " + kind + ", not a journal, a pen capture or an input script");
  input.track = input::parse_script(text, path, tick_rate, longest);
  input::require_something_to_play(input.track, path);
  return input;
}

Simulation make_session_simulation(const SessionInput& input) {
  if (!input.journal) return make_drawing_simulation(input.seed);
  const journal::JournalHeader& header = input.journal->header;
  return session_mode(header.mode, input.path).start(header, input.path);
}

}  // namespace sks::game
