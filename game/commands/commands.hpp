#pragma once
// The subcommands of `sketchstage`. Each returns the process exit code and prints its one-line
// summary on success; errors are thrown as std::runtime_error and reported by main.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/presentation_style.hpp"
#include "engine/input/session_length.hpp"
#include "engine/platform/headless_context.hpp"

namespace sks::game {

struct DrawOptions {
  std::optional<std::string> record_path;  // default: a new file in the user data folder
  std::uint32_t frame_delay_ms = 0;        // tests: every frame this much slower
};

struct ReplayOptions {
  std::string input_path;
  bool headless = false;
  double max_hours = input::default_longest_session_hours;  // the longest session a script or capture may imply
  std::optional<std::string> frames_dir;
  int width = 1280;
  int height = 720;
  std::uint32_t every = 1;  // write a frame every N ticks
  double speed = 1.0;
  int msaa = 0;  // samples a pixel in windows and frames, 1: no anti-aliasing; 0: 4 (1 in a window on a software renderer)
  DrawingStyle style = DrawingStyle::shaded;  // --style: how a presentation is drawn (V moves it on)
  platform::HeadlessGl gl = platform::HeadlessGl::automatic;  // --gl: off-screen frames by EGL on a GPU or by OSMesa
};

struct RecordOptions {
  std::optional<std::string> script_path;  // exactly one of script_path and hid_path
  double max_hours = input::default_longest_session_hours;  // the longest session a script or capture may imply
  std::optional<std::string> hid_path;     // a pen capture (hid-recorder text)
  std::string out_path;
  std::optional<std::string> area;         // with hid_path: "LEFT,TOP,RIGHT,BOTTOM", fractions of the tablet
  double softness = 0.0;                   // with hid_path: the pressure curve's parameter, -1..1
};

struct ScriptOptions {
  std::string journal_path;
  std::optional<std::string> out_path;  // none: the script goes to stdout
};

struct HashOptions {
  std::string input_path;
  std::uint32_t every = 1;
  double max_hours = input::default_longest_session_hours;  // the longest session a script or capture may imply
};

struct StudioOptions {
  std::optional<std::string> document_path;  // the document to open; Ctrl+S saves it back
  double max_hours = input::default_longest_session_hours;  // the longest session a script or capture may imply
  std::optional<std::string> script_path;    // a scripted session, run off-screen
  std::optional<std::string> recover_path;   // a studio journal to go on from
  bool headless = false;                     // with --recover: restore and save, no window
  std::optional<std::string> record_path;    // the journal to write (a live session's default: a new file)
  std::optional<std::string> frames_dir;
  std::uint32_t every = 1;
  int width = 1280;
  int height = 720;
  std::optional<std::string> save_path;      // the document at the end (JSON)
  std::optional<std::string> svg_path;
  std::uint32_t frame_delay_ms = 0;          // tests: every window frame this much slower
  int msaa = 0;  // samples a pixel in windows and frames, 1: no anti-aliasing; 0: 4 (1 in a window on a software renderer)
};

struct GesturesTrainOptions {
  std::vector<std::string> data_paths;  // JSON-lines files or folders of them, or recorded sessions
  std::string out_path;
  // For recorded sessions (journals, input scripts): what their strokes are, in drawing order.
  std::string classes;
  std::size_t per_class = 0;
};

struct PresentOptions {
  std::string scene_path;
  std::optional<std::string> script_path;
  double max_hours = input::default_longest_session_hours;  // the longest session a script or capture may imply  // a scripted presentation; without it, the live window
  std::optional<std::string> recover_path; // a presentation's journal to go on from (its scene from the journal)
  bool headless = false;                   // with script_path: off-screen; with recover_path: restore and save
  std::uint32_t viewpoint = 0;             // live: the viewpoint to start at
  std::optional<std::string> record_path;  // the journal to write (live default: a new file)
  std::optional<std::string> save_path;    // the presented deformations, as glTF (live: where Ctrl+S writes)
  std::optional<std::string> frames_dir;   // with script_path: PNG frames
  std::uint32_t every = 1;
  int width = 1280;
  int height = 720;
  std::uint32_t frame_delay_ms = 0;        // tests: every window frame this much slower
  int msaa = 0;  // samples a pixel in windows and frames, 1: no anti-aliasing; 0: 4 (1 in a window on a software renderer)
  DrawingStyle style = DrawingStyle::shaded;  // --style: how a presentation is drawn (V moves it on)
  platform::HeadlessGl gl = platform::HeadlessGl::automatic;  // --gl: off-screen frames by EGL on a GPU or by OSMesa
};

struct GesturesDrawOptions {
  std::string classes;  // comma-separated, in the order they are asked for
  std::size_t per_class = 5;
  std::string out_path;
  std::optional<std::string> record_path;  // default: a new file in the user data folder
};

struct GesturesClassifyOptions {
  std::string set_path;
  std::string stroke_path;
};

struct GesturesEvalOptions {
  std::string data_dir;
  std::size_t k = 5;
  std::size_t splits = 10;
  std::uint64_t seed = 1;
  std::string recognizer = "combined";
  bool reject = false;
  bool unseen = false;
  double partial = 0.0;
  bool json = false;
};

struct HidCaptureOptions {
  std::string device;  // an index from `hid list` or a /dev/hidrawN path
  std::string out_path;
  double seconds = 10.0;
};

struct SceneImageOptions {
  std::string scene_path;
  std::string out_path;      // PNG, or OpenEXR (linear float) for a .exr name
  int width = 1280;
  int height = 720;
  std::string viewpoint = "0";  // in document order, or "auto": the overview framed on the buildings
  bool no_shadows = false;
  std::string hud;           // a HUD line over the top-left corner; empty: none
  std::string sun_time;      // "2026-06-21T15:00" on the site's clock: the sun where it stands then; empty: the file's
  std::optional<double> latitude_deg;   // the site's place and clock, over the scene's own
  std::optional<double> longitude_deg;
  std::optional<double> utc_offset_hours;
  std::optional<double> north_deg;
  int msaa = 0;  // samples a pixel in windows and frames, 1: no anti-aliasing; 0: 4 (1 in a window on a software renderer)
  DrawingStyle style = DrawingStyle::shaded;  // --style: how a presentation is drawn (V moves it on)
  platform::HeadlessGl gl = platform::HeadlessGl::automatic;  // --gl: off-screen frames by EGL on a GPU or by OSMesa
};

struct VerifyOptions {
  std::vector<std::string> paths;  // journals, and folders of them
  unsigned jobs = 1;               // 0: one a core
  std::string junit_path;          // a JUnit XML report to write (empty: none)
  std::string shard;               // "K/N": only the K-th of N shards (empty: all)
};

struct HidDecodeOptions {
  std::string input_path;  // a hid-recorder capture
  bool json = false;
  std::string firmware;    // the device's firmware string, which a capture does not hold
  std::string device_table_path;  // a device table to read instead of the shipped one (empty: shipped)
};

int run_draw(const DrawOptions& options);
int run_studio(const StudioOptions& options);
int run_studio_window(const StudioOptions& options);
int run_replay(const ReplayOptions& options);
int run_verify(const VerifyOptions& options);
int run_record(const RecordOptions& options);
int run_hash(const HashOptions& options);
int run_script(const ScriptOptions& options);
int run_gestures_train(const GesturesTrainOptions& options);
int run_present_script(const PresentOptions& options);
int run_present_window(const PresentOptions& options);
int run_present_recovered_headless(const PresentOptions& options);
int run_gestures_draw(const GesturesDrawOptions& options);
int run_gestures_classify(const GesturesClassifyOptions& options);
int run_gestures_eval(const GesturesEvalOptions& options);
// Exit 0 when every report is a pen report or another collection's (pad, mouse, keyboard),
// hid_decode_skipped_reports when some were skipped as faulty (too short or empty, an unknown ID).
inline constexpr int hid_decode_skipped_reports = 3;
int run_hid_decode(const HidDecodeOptions& options);
int run_hid_list();
int run_hid_udev_rules();
int run_hid_capture(const HidCaptureOptions& options);
struct SiteAddOptions {
  std::string site_path;
  std::string shape_path;  // a studio document
  std::string out_path;
  double x = 0.0, z = 0.0;  // where the footprint's centroid stands, metres
  double height = 30.0;     // metres (a footprint's)
  double metres_per_pixel = 0.1;
  std::optional<int> importance;  // default: the site's mean
  bool profile = false;     // the shape is a side profile: revolve it into a round tower
};

// `site add SITE --shape SHAPE.json --at X,Z --out OUT`: a studio shape made a building of the site.
int run_site_add(const SiteAddOptions& options);

// `scene check FILE`: loads a presentation scene and prints its summary.
int run_scene_check(const std::string& path);
// `scene render FILE --out PNG`: one frame of the site from a viewpoint, rendered off-screen.
int run_scene_render(const SceneImageOptions& options);

}  // namespace sks::game
