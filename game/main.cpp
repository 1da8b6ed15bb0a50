// sketchstage: the command line. Each subcommand prints a one-line summary on success; failures
// print one message naming the file and the fault, and exit non-zero.

#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "engine/core/temporary_files.hpp"
#include "game/commands/commands.hpp"
#include "game/verify_corpus.hpp"
#include "game/version.hpp"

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

// `--size WxH` for a window or frames, checked while parsing: one message for every command.
const CLI::Validator frame_size(
    [](std::string& text) -> std::string {
      int width = 0, height = 0;
      if (!parse_size(text, width, height)) return "'" + text + "' is not WxH (for example 1280x720)";
      if (width < 16 || height < 16 || width > 8192 || height > 8192) return "'" + text + "': must be between 16x16 and 8192x8192";
      return "";
    },
    "WxH");

// A slow machine, for tests of the live windows: every frame takes this much longer.
void add_frame_delay_option(CLI::App* cmd, std::uint32_t& delay_ms) {
  cmd->add_option("--frame-delay-ms", delay_ms, "Make every window frame this many milliseconds slower (for tests)")
      ->group("Testing")
      ->check(CLI::Range(0, 2000));
}

void add_max_hours_option(CLI::App* cmd, double& hours) {
  cmd->add_option("--max-hours", hours, "The longest session a script or pen capture may imply; one past it is refused before any work")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 9000.0));
}

void add_size_option(CLI::App* cmd, int& width, int& height, const char* what) {
  cmd->add_option_function<std::string>("--size", [&width, &height](const std::string& text) { parse_size(text, width, height); }, what)
      ->check(frame_size)
      ->default_str("1280x720");
}

void add_msaa_option(CLI::App* cmd, int& samples) {
  cmd->add_option("--msaa", samples,
                  "Anti-aliasing: samples a pixel, 1 turns it off (default 4; 1 in a window on a software renderer such as llvmpipe)")
      ->check(CLI::Range(1, 16));
}

void add_style_option(CLI::App* cmd, sks::DrawingStyle& style) {
  cmd->add_option_function<std::string>(
         "--style",
         [&style](const std::string& name) {
           using sks::DrawingStyle;
           style = name == "sketch" ? DrawingStyle::sketch : name == "outlined" ? DrawingStyle::outlined : DrawingStyle::shaded;
         },
         "How the site is drawn: shaded (lit, with materials), outlined (and its silhouette and crease lines) or sketch "
         "(graphite lines and hatching on paper); V moves a presentation on to the next")
      ->check(CLI::IsMember({"shaded", "outlined", "sketch"}))
      ->default_str("shaded");
}

void add_gl_option(CLI::App* cmd, sks::platform::HeadlessGl& gl) {
  cmd->add_option_function<std::string>(
         "--gl",
         [&gl](const std::string& name) {
           using sks::platform::HeadlessGl;
           gl = name == "egl" ? HeadlessGl::egl : name == "osmesa" ? HeadlessGl::osmesa : HeadlessGl::automatic;
         },
         "Off-screen frames: egl (a GPU with no display, or Mesa's software device), osmesa (llvmpipe), or auto: EGL on "
         "a GPU where there is one, OSMesa otherwise")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}))
      ->default_str("auto");
}

// CLI::ExistingFile's check, worded as the readers word theirs ("FILE: what is wrong").
const CLI::Validator existing_file(
    [](std::string& path) -> std::string {
      std::error_code error;
      const std::filesystem::file_status status = std::filesystem::status(path, error);
      if (!std::filesystem::exists(status)) return path + ": no such file";
      if (std::filesystem::is_directory(status)) return path + ": is a folder, not a file";
      return "";
    },
    "FILE");

const CLI::Validator existing_path(
    [](std::string& path) -> std::string {
      std::error_code error;
      return std::filesystem::exists(path, error) ? "" : path + ": no such file or folder";
    },
    "PATH");

const CLI::Validator existing_folder(
    [](std::string& path) -> std::string {
      std::error_code error;
      const std::filesystem::file_status status = std::filesystem::status(path, error);
      if (!std::filesystem::exists(status)) return path + ": no such folder";
      if (!std::filesystem::is_directory(status)) return path + ": is a file, not a folder";
      return "";
    },
    "DIR");

}  // namespace

int main(int argc, char** argv) {
  using namespace sks::game;
  sks::remove_temporaries_on_signals();
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, said and handled as a full disk
  // is, instead of killing the program.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"sketchstage: pen-driven drawing and presentation on a deterministic, replayable engine"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", version_line());

  DrawOptions draw;
  auto* draw_cmd = app.add_subcommand("draw", "Open the drawing window; every input is recorded to a journal");
  draw_cmd->add_option("--record", draw.record_path, "Journal to write (default: a new file in the user data folder)");
  add_frame_delay_option(draw_cmd, draw.frame_delay_ms);

  ReplayOptions replay;
  auto* replay_cmd = app.add_subcommand("replay", "Play a journal or input script, in a window or headless");
  add_max_hours_option(replay_cmd, replay.max_hours);
  replay_cmd->add_option("file", replay.input_path, "Journal (.ssrec) or input script")->required()->check(existing_file);
  replay_cmd->add_flag("--headless", replay.headless, "Render off-screen (OSMesa) as fast as possible");
  replay_cmd->add_option("--frames", replay.frames_dir, "Folder to write PNG frames into");
  add_size_option(replay_cmd, replay.width, replay.height, "Frame size WxH");
  add_msaa_option(replay_cmd, replay.msaa);
  add_style_option(replay_cmd, replay.style);
  add_gl_option(replay_cmd, replay.gl);
  replay_cmd->add_option("--every", replay.every, "Write a frame every N ticks")->capture_default_str()->check(CLI::PositiveNumber);
  replay_cmd->add_option("--speed", replay.speed, "Playback speed in a window")->capture_default_str()->check(CLI::PositiveNumber);

  VerifyOptions verify;
  auto* verify_cmd = app.add_subcommand("verify", "Replay journals headless and check every recorded state hash");
  verify_cmd->add_option("file", verify.paths, "Journals (.ssrec), or folders of them")->required()->check(existing_path);
  verify_cmd->add_option("--jobs", verify.jobs, "Journals verified at a time (0: one a core)")->capture_default_str();
  verify_cmd->add_option("--junit", verify.junit_path, "Write a JUnit XML report, one test case a journal");
  verify_cmd->add_option("--shard", verify.shard, "Verify only shard K of N (a stable split by file name), e.g. 2/4")
      ->check(CLI::Validator([](std::string& text) { return parse_shard(text) ? std::string() : text + ": not K/N with 1 <= K <= N"; }, "K/N"));

  RecordOptions record;
  auto* record_cmd = app.add_subcommand("record", "Turn an input script or a pen capture into a journal with state hashes");
  add_max_hours_option(record_cmd, record.max_hours);
  auto* record_script = record_cmd->add_option("--script", record.script_path, "Input script")->check(existing_file);
  auto* record_hid = record_cmd->add_option("--hid", record.hid_path, "Pen capture (.hid, hid-recorder text), drawn through the pen mapping")
                         ->check(existing_file)->excludes(record_script);
  record_cmd->add_option("--out", record.out_path, "Journal to write (.ssrec); replaced only when complete")->required();
  record_cmd->add_option("--area", record.area, "With --hid: the tablet area mapped onto the canvas, LEFT,TOP,RIGHT,BOTTOM in fractions")
      ->needs(record_hid);
  record_cmd->add_option("--softness", record.softness, "With --hid: the pressure curve, -1 (firm) to 1 (soft); 0 is linear")
      ->capture_default_str()->check(CLI::Range(-1.0, 1.0))->needs(record_hid);

  HashOptions hash;
  auto* hash_cmd = app.add_subcommand("hash", "Print 'tick hash' lines for a journal or script");
  add_max_hours_option(hash_cmd, hash.max_hours);
  hash_cmd->add_option("file", hash.input_path, "Journal or input script")->required()->check(existing_file);
  hash_cmd->add_option("--every", hash.every, "Print every N ticks")->capture_default_str()->check(CLI::PositiveNumber);

  ScriptOptions script;
  auto* script_cmd = app.add_subcommand("script", "Write a journal's events as an input script that replays to the same hashes");
  script_cmd->add_option("journal", script.journal_path, "Journal (.ssrec)")->required()->check(existing_file);
  script_cmd->add_option("--out", script.out_path, "Script to write; replaced only when complete (default: standard output)");

  StudioOptions studio;
  auto* studio_cmd = app.add_subcommand("studio", "Grow a 2D shape with pen strokes in the contour studio window");
  add_max_hours_option(studio_cmd, studio.max_hours);
  studio_cmd->add_option("document", studio.document_path,
                          "Contour document (JSON) to open; Ctrl+S saves it back (in a window, one not there yet is a new document)");
  studio_cmd->add_option("--script", studio.script_path, "Play a scripted session of pen strokes (in a window; off-screen with --headless)")
      ->check(existing_file);
  studio_cmd->add_option("--recover", studio.recover_path, "Go on from a studio journal (after a crash, say)")->check(existing_file);
  studio_cmd->add_flag("--headless", studio.headless, "With --script: off-screen; with --recover: restore the session and save it, no window");
  studio_cmd->add_option("--record", studio.record_path, "Journal to write (a live session's default: a new file in the user data folder)");
  studio_cmd->add_option("--frames", studio.frames_dir, "With --script: folder to write PNG frames into");
  studio_cmd->add_option("--every", studio.every, "Write a frame every N ticks")->capture_default_str()->check(CLI::PositiveNumber);
  add_size_option(studio_cmd, studio.width, studio.height, "Frame size WxH");
  add_msaa_option(studio_cmd, studio.msaa);
  studio_cmd->add_option("--save", studio.save_path, "Contour document to write at the end (JSON); in the window, where Ctrl+S saves");
  studio_cmd->add_option("--svg", studio.svg_path, "SVG of the final contour");
  add_frame_delay_option(studio_cmd, studio.frame_delay_ms);

  PresentOptions present;
  auto* present_cmd = app.add_subcommand("present", "Present a site of buildings (glTF) from its viewpoints, deformed by sketched gestures");
  add_max_hours_option(present_cmd, present.max_hours);
  present_cmd->add_option("scene", present.scene_path, "Scene (.gltf or .glb); with --recover, the journal's")->check(existing_file);
  auto* present_script = present_cmd->add_option("--script", present.script_path, "Play a scripted presentation (in a window; off-screen with --headless)")
      ->check(existing_file);
  present_cmd->add_option("--recover", present.recover_path,
                          "Go on from a presentation's journal (after a crash, say), in the window")
      ->check(existing_file)->excludes(present_script);
  present_cmd->add_flag("--headless", present.headless, "With --script: off-screen; with --recover: restore and --save, no window");
  present_cmd->add_option("--viewpoint", present.viewpoint, "Live: the viewpoint to start at, 0 for the file's first camera")
      ->capture_default_str()->excludes(present_script);
  present_cmd->add_option("--record", present.record_path, "Journal to write (live default: a new file in the user data folder)");
  present_cmd->add_option("--save", present.save_path,
                          "Scene to write with the presented deformations (glTF); live, where Ctrl+S writes (default SCENE-presented.gltf)");
  present_cmd->add_option("--frames", present.frames_dir, "With --script: folder to write PNG frames into")->needs(present_script);
  present_cmd->add_option("--every", present.every, "Write a frame every N ticks")->capture_default_str()->check(CLI::PositiveNumber);
  add_size_option(present_cmd, present.width, present.height, "Window or frame size WxH");
  add_msaa_option(present_cmd, present.msaa);
  add_style_option(present_cmd, present.style);
  add_gl_option(present_cmd, present.gl);
  add_frame_delay_option(present_cmd, present.frame_delay_ms);

  auto* gestures_cmd = app.add_subcommand("gestures", "Train, apply and evaluate gesture recognizers");
  gestures_cmd->require_subcommand(1);
  GesturesTrainOptions gestures_train;
  auto* train_cmd = gestures_cmd->add_subcommand("train", "Train a gesture set from labelled JSON-lines strokes or recorded sessions");
  train_cmd->add_option("--data", gestures_train.data_paths,
                        "JSON-lines files, folders of .jsonl files, or recorded sessions (journals, input scripts) with --classes")
      ->required()
      ->check(existing_path);
  train_cmd->add_option("--out", gestures_train.out_path, "Gesture set to write (JSON)")->required();
  train_cmd->add_option("--classes", gestures_train.classes, "For recorded sessions: the gestures drawn, comma-separated, in order");
  train_cmd->add_option("--per-class", gestures_train.per_class, "For recorded sessions: strokes drawn of each gesture")->check(CLI::PositiveNumber);
  GesturesDrawOptions gestures_draw;
  auto* gdraw_cmd = gestures_cmd->add_subcommand("draw", "Draw each gesture a few times in a window and train a set from them");
  gdraw_cmd->add_option("--classes", gestures_draw.classes, "The gestures to draw, comma-separated, in the order asked for")->required();
  gdraw_cmd->add_option("--per-class", gestures_draw.per_class, "Strokes of each gesture")->capture_default_str()->check(CLI::PositiveNumber);
  gdraw_cmd->add_option("--out", gestures_draw.out_path, "Gesture set to write (JSON)")->required();
  gdraw_cmd->add_option("--record", gestures_draw.record_path, "Journal to write (default: a new file in the user data folder)");
  GesturesClassifyOptions gestures_classify;
  auto* classify_cmd = gestures_cmd->add_subcommand("classify", "Classify strokes: one line per stroke in, one result per line out");
  classify_cmd->add_option("--set", gestures_classify.set_path, "Gesture set (JSON)")->required()->check(existing_file);
  classify_cmd->add_option("--stroke", gestures_classify.stroke_path, "Strokes, JSON lines with \"points\"")->required()->check(existing_file);
  GesturesEvalOptions gestures_eval;
  auto* eval_cmd = gestures_cmd->add_subcommand("eval", "User-dependent evaluation: per subject and speed, train on k strokes per class, test on the rest");
  eval_cmd->add_option("--data", gestures_eval.data_dir, "Folder of .jsonl files")->required()->check(existing_folder);
  eval_cmd->add_option("--k", gestures_eval.k, "Training strokes per class")->required()->check(CLI::PositiveNumber);
  eval_cmd->add_option("--splits", gestures_eval.splits, "Random splits per subject and speed")->capture_default_str()->check(CLI::PositiveNumber);
  eval_cmd->add_option("--seed", gestures_eval.seed, "Seed of the splits")->capture_default_str();
  eval_cmd->add_option("--recognizer", gestures_eval.recognizer, "rubine, template, combined, or protractor (the published baseline)")
      ->capture_default_str()->check(CLI::IsMember({"rubine", "template", "combined", "protractor"}));
  eval_cmd->add_flag("--reject", gestures_eval.reject, "Apply rejection; rejected strokes count as errors");
  eval_cmd->add_flag("--unseen", gestures_eval.unseen, "Also leave each class out of training and report how many of its strokes are rejected");
  eval_cmd->add_option("--partial", gestures_eval.partial, "Cut test strokes to this share of their path and use the drawing hint (0 to 1)")
      ->check(CLI::Range(0.0, 1.0));
  eval_cmd->add_flag("--json", gestures_eval.json, "Print one JSON object");

  auto* hid_cmd = app.add_subcommand("hid", "Pen tablets: list them, capture their HID reports, decode captures");
  hid_cmd->require_subcommand(1);
  auto* hid_list_cmd = hid_cmd->add_subcommand("list", "The HID devices plugged in: vid:pid, name, interface, whether a pen was found");
  auto* hid_udev_cmd = hid_cmd->add_subcommand(
      "udev-rules", "Print the udev rules that let the logged-in user read the device table's tablets (an install puts them in place)");
  HidCaptureOptions hid_capture;
  auto* hid_capture_cmd = hid_cmd->add_subcommand("capture", "Record a device's raw reports to a hid-recorder capture");
  hid_capture_cmd->add_option("--device", hid_capture.device, "An index from `hid list` or a /dev/hidrawN path")->required();
  hid_capture_cmd->add_option("--out", hid_capture.out_path, "Capture to write (.hid); replaced only when complete")->required();
  hid_capture_cmd->add_option("--seconds", hid_capture.seconds, "How long to capture (Ctrl+C stops early)")
      ->capture_default_str()->check(CLI::Range(0.001, 86400.0));
  HidDecodeOptions hid_decode;
  auto* hid_decode_cmd = hid_cmd->add_subcommand(
      "decode", "One line per input report of a hid-recorder capture; pen reports decoded, the others said why not. "
                "Exit 3 when some were skipped as faulty (too short, an unknown report ID)");
  hid_decode_cmd->add_option("file", hid_decode.input_path, "Capture (.hid, hid-recorder text)")->required()->check(existing_file);
  hid_decode_cmd->add_flag("--json", hid_decode.json, "One JSON object per line; the summary goes to stderr");
  hid_decode_cmd->add_option("--firmware", hid_decode.firmware,
                             "The tablet's firmware string (string descriptor 201 on Huion), which a capture does not hold: picks the device table row that needs it");
  hid_decode_cmd->add_option("--device-table", hid_decode.device_table_path,
                             "A device table (the format of assets/tablets/devices.txt) to read instead of the one built in: try a row before it ships")
      ->check(existing_file);
  auto* scene_cmd = app.add_subcommand("scene", "Presentation scenes (glTF)");
  scene_cmd->require_subcommand(1);
  std::string scene_path;
  auto* scene_check_cmd = scene_cmd->add_subcommand("check", "Load a glTF scene and print what it holds, or the first fault");
  scene_check_cmd->add_option("file", scene_path, "glTF scene (.gltf or .glb)")->required()->check(existing_file);
  SceneImageOptions scene_render;
  const auto add_render_options = [&](CLI::App* cmd) {
    cmd->add_option("file", scene_render.scene_path, "glTF scene (.gltf or .glb)")->required()->check(existing_file);
    cmd->add_option("--out", scene_render.out_path, "Image to write: PNG, or linear-light OpenEXR for a .exr name")->required();
    add_size_option(cmd, scene_render.width, scene_render.height, "Frame size WxH");
    add_msaa_option(cmd, scene_render.msaa);
    add_style_option(cmd, scene_render.style);
    add_gl_option(cmd, scene_render.gl);
    cmd->add_option("--viewpoint", scene_render.viewpoint,
                    "Viewpoint by number (0: the file's first camera, or the first framed one where it has none) or "
                    "name; auto: the overview framed on the buildings")->capture_default_str();
    cmd->add_flag("--no-shadows", scene_render.no_shadows, "Skip the shadow pass");
    cmd->add_option("--hud", scene_render.hud, "A HUD line to draw at the top-left");
    auto* sun = cmd->add_option("--sun", scene_render.sun_time,
                    "The sun where it stands at this date and time on the site's clock (2026-06-21T15:00, or ...Z for UTC)");
    cmd->add_option("--lat", scene_render.latitude_deg, "With --sun: the site's latitude, degrees north")->check(CLI::Range(-90.0, 90.0))->needs(sun);
    cmd->add_option("--lon", scene_render.longitude_deg, "With --sun: the site's longitude, degrees east")->check(CLI::Range(-180.0, 180.0))->needs(sun);
    cmd->add_option("--tz", scene_render.utc_offset_hours, "With --sun: the site's clock, hours ahead of UTC (daylight saving included)")
        ->check(CLI::Range(-12.0, 14.0))->needs(sun);
    cmd->add_option("--north", scene_render.north_deg, "With --sun: true north, degrees clockwise from the scene's -z")
        ->check(CLI::Range(-360.0, 360.0))->needs(sun);
  };
  auto* scene_render_cmd = scene_cmd->add_subcommand("render", "Render one frame of a scene from a viewpoint to an image, off-screen");
  add_render_options(scene_render_cmd);
  auto* render_cmd = app.add_subcommand("render", "Render one frame of a scene from a viewpoint to an image, off-screen (as `scene render`)");
  add_render_options(render_cmd);
  auto* site_cmd = app.add_subcommand("site", "Add to a presentation site");
  site_cmd->require_subcommand(1);
  SiteAddOptions site_add;
  std::vector<double> site_at;
  auto* site_add_cmd = site_cmd->add_subcommand("add", "Make a building from a studio shape: a footprint raised, or a profile revolved");
  site_add_cmd->add_option("site", site_add.site_path, "glTF site (.gltf or .glb)")->required()->check(existing_file);
  site_add_cmd->add_option("--shape", site_add.shape_path, "Studio document (.json): a footprint seen from above, or a side profile")
      ->required()->check(existing_file);
  site_add_cmd->add_option("--at", site_at, "X,Z: where the footprint's centre stands, metres")->required()->delimiter(',')->expected(2);
  site_add_cmd->add_option("--height", site_add.height, "A footprint's height, metres")->check(CLI::Range(0.1, 2000.0))->capture_default_str();
  site_add_cmd->add_option("--metres-per-pixel", site_add.metres_per_pixel, "The drawing's scale")
      ->check(CLI::Range(1e-4, 100.0))->capture_default_str();
  site_add_cmd->add_option("--importance", site_add.importance, "1 to 10 (default: the site's mean)")->check(CLI::Range(1, 10));
  site_add_cmd->add_flag("--profile", site_add.profile, "The shape is a side profile: revolve it into a round tower");
  site_add_cmd->add_option("--out", site_add.out_path, "The site with the building, same kind of file (may be the site itself)")->required();

  // A usage fault is one line on stderr, like every other fault; --help and --version print as CLI11 prints them.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "sketchstage: %s\n", e.what());
    return 2;
  }
  // A bare `sketchstage` lists what it can do, as --help does.
  if (app.get_subcommands().empty()) {
    std::printf("%s", app.help().c_str());
    return 0;
  }
  try {
    if (*draw_cmd) return run_draw(draw);
    if (*replay_cmd) return run_replay(replay);
    if (*verify_cmd) return run_verify(verify);
    if (*studio_cmd) {
      // A window may start a new document at a path; a scripted session starts from one that is there.
      if (studio.script_path && studio.document_path && !std::filesystem::exists(*studio.document_path)) {
        std::fprintf(stderr, "sketchstage: %s: no such file\n", studio.document_path->c_str());
        return 2;
      }
      return run_studio(studio);
    }
    if (*record_cmd) {
      if (!record.script_path && !record.hid_path) {
        std::fprintf(stderr, "sketchstage: record needs --script or --hid\n");
        return 2;
      }
      return run_record(record);
    }
    if (*hash_cmd) return run_hash(hash);
    if (*script_cmd) return run_script(script);
    if (*present_cmd) {
      if (present.headless && !present.script_path && !present.recover_path)
        throw std::runtime_error("--headless needs --script S or --recover JOURNAL: a live presentation needs a window");
      if (present.recover_path && !present.scene_path.empty())
        throw std::runtime_error("--recover takes the scene from the journal: give no SCENE");
      if (!present.recover_path && present.scene_path.empty()) throw std::runtime_error("present needs a SCENE (.gltf or .glb)");
      if (present.script_path) return run_present_script(present);
      return present.recover_path && present.headless ? run_present_recovered_headless(present) : run_present_window(present);
    }
    if (*train_cmd) return run_gestures_train(gestures_train);
    if (*gdraw_cmd) return run_gestures_draw(gestures_draw);
    if (*classify_cmd) return run_gestures_classify(gestures_classify);
    if (*eval_cmd) return run_gestures_eval(gestures_eval);
    if (*hid_decode_cmd) return run_hid_decode(hid_decode);
    if (*hid_list_cmd) return run_hid_list();
    if (*hid_udev_cmd) return run_hid_udev_rules();
    if (*hid_capture_cmd) return run_hid_capture(hid_capture);
    if (*scene_check_cmd) return run_scene_check(scene_path);
    if (*site_add_cmd) {
      site_add.x = site_at[0];
      site_add.z = site_at[1];
      return run_site_add(site_add);
    }
    if (*scene_render_cmd || *render_cmd) return run_scene_render(scene_render);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sketchstage: %s\n", e.what());
    return 1;
  }
  return 0;
}
