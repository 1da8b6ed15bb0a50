// sketchstage: the command line. Each subcommand prints a one-line summary on success; failures
// print one message naming the file and the fault, and exit non-zero.

#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "game/commands/commands.hpp"

namespace {

// "1280x720" -> width and height; false if malformed.
bool parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  if (x == std::string::npos) return false;
  try {
    std::size_t used = 0;
    width = std::stoi(text.substr(0, x), &used);
    if (used != x) return false;
    height = std::stoi(text.substr(x + 1), &used);
    return used == text.size() - x - 1;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sks::game;
  CLI::App app{"sketchstage: pen-driven drawing and presentation on a deterministic, replayable engine"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SKETCHSTAGE_VERSION);

  DrawOptions draw;
  auto* draw_cmd = app.add_subcommand("draw", "Open the drawing window; every input is recorded to a journal");
  draw_cmd->add_option("--record", draw.record_path, "Journal to write (default: a new file in the user data folder)");

  ReplayOptions replay;
  std::string size_text = "1280x720";
  auto* replay_cmd = app.add_subcommand("replay", "Play a journal or input script, in a window or headless");
  replay_cmd->add_option("file", replay.input_path, "Journal (.ssrec) or input script")->required()->check(CLI::ExistingFile);
  replay_cmd->add_flag("--headless", replay.headless, "Render off-screen (OSMesa) as fast as possible");
  replay_cmd->add_option("--frames", replay.frames_dir, "Folder to write PNG frames into");
  replay_cmd->add_option("--size", size_text, "Frame size WxH")->capture_default_str();
  replay_cmd->add_option("--every", replay.every, "Write a frame every N ticks")->capture_default_str()->check(CLI::PositiveNumber);
  replay_cmd->add_option("--speed", replay.speed, "Playback speed in a window")->capture_default_str()->check(CLI::PositiveNumber);

  std::string verify_path;
  auto* verify_cmd = app.add_subcommand("verify", "Replay a journal headless and check every recorded state hash");
  verify_cmd->add_option("file", verify_path, "Journal (.ssrec)")->required()->check(CLI::ExistingFile);

  RecordOptions record;
  auto* record_cmd = app.add_subcommand("record", "Turn an input script into a journal with state hashes");
  record_cmd->add_option("--script", record.script_path, "Input script")->required()->check(CLI::ExistingFile);
  record_cmd->add_option("--out", record.out_path, "Journal to write (.ssrec); replaced only when complete")->required();

  HashOptions hash;
  auto* hash_cmd = app.add_subcommand("hash", "Print 'tick hash' lines for a journal or script");
  hash_cmd->add_option("file", hash.input_path, "Journal or input script")->required()->check(CLI::ExistingFile);
  hash_cmd->add_option("--every", hash.every, "Print every N ticks")->capture_default_str()->check(CLI::PositiveNumber);

  StudioOptions studio;
  std::string studio_size = "1280x720";
  auto* studio_cmd = app.add_subcommand("studio", "Grow a 2D shape with pen strokes in the contour studio window");
  studio_cmd->add_option("document", studio.document_path, "Contour document (JSON) to open; Ctrl+S saves it back");
  studio_cmd->add_option("--script", studio.script_path, "Run a scripted session of pen strokes off-screen")->check(CLI::ExistingFile);
  studio_cmd->add_option("--recover", studio.recover_path, "Go on from a studio journal (after a crash, say)")->check(CLI::ExistingFile);
  studio_cmd->add_flag("--headless", studio.headless, "With --recover: restore the session and save it, without a window");
  studio_cmd->add_option("--record", studio.record_path, "Journal to write (a live session's default: a new file in the user data folder)");
  studio_cmd->add_option("--frames", studio.frames_dir, "With --script: folder to write PNG frames into");
  studio_cmd->add_option("--every", studio.every, "Write a frame every N ticks")->capture_default_str()->check(CLI::PositiveNumber);
  studio_cmd->add_option("--size", studio_size, "Frame size WxH")->capture_default_str();
  studio_cmd->add_option("--save", studio.save_path, "Contour document to write at the end (JSON); in the window, where Ctrl+S saves");
  studio_cmd->add_option("--svg", studio.svg_path, "SVG of the final contour");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*draw_cmd) return run_draw(draw);
    if (*replay_cmd) {
      if (!parse_size(size_text, replay.width, replay.height)) {
        std::fprintf(stderr, "sketchstage: --size '%s' is not WxH (for example 1280x720)\n", size_text.c_str());
        return 2;
      }
      return run_replay(replay);
    }
    if (*verify_cmd) return run_verify(verify_path);
    if (*studio_cmd) {
      if (!parse_size(studio_size, studio.width, studio.height)) {
        std::fprintf(stderr, "sketchstage: --size '%s' is not WxH (for example 1280x720)\n", studio_size.c_str());
        return 2;
      }
      return run_studio(studio);
    }
    if (*record_cmd) return run_record(record);
    if (*hash_cmd) return run_hash(hash);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sketchstage: %s\n", e.what());
    return 1;
  }
  return 0;
}
