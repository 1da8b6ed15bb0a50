// `sketchstage gestures train | classify | eval`: gesture sets from labelled strokes, strokes
// classified with a set, and the user-dependent evaluation of the recognizers.

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/gesture_drawing.hpp"
#include "game/session_input.hpp"
#include "systems/recognition/gesture_eval.hpp"
#include "systems/recognition/gesture_set.hpp"

namespace sks::game {

namespace {

using namespace sks::recognition;

void append(std::vector<LabelledStroke>& to, std::vector<LabelledStroke> more) {
  to.insert(to.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
}

std::vector<LabelledStroke> read_all(const std::vector<std::string>& paths) {
  std::vector<LabelledStroke> strokes;
  for (const std::string& path : paths)
    for (const std::string& file : gesture_files(path)) append(strokes, read_labelled_strokes(file));
  return strokes;
}

// A folder or a .jsonl file holds labelled strokes; any other file is a recorded session.
bool is_recorded_session(const std::string& path) {
  return !std::filesystem::is_directory(path) && std::filesystem::path(path).extension() != ".jsonl";
}

// The strokes a recorded session (journal or input script) ends with, labelled by the plan.
std::vector<LabelledStroke> read_session(const std::string& path, const GestureDrawingPlan& plan) {
  const SessionInput input = load_session_input(path);
  if (input.journal && input.journal->damage)
    std::fprintf(stderr, "%s; training on what was recorded before it\n", journal::describe_damage(*input.journal, path).c_str());
  Simulation simulation = make_session_simulation(input);
  TrackPlayer player(simulation, input.track);
  while (!player.finished()) player.step();
  std::vector<LabelledStroke> labelled = label_drawn_strokes(plan, drawn_strokes(simulation.world()));
  if (labelled.empty()) throw std::runtime_error(path + ": the session has no finished strokes to train on");
  return labelled;
}

RecognizerKind kind_of(const std::string& name) {
  if (name == "rubine") return RecognizerKind::rubine;
  if (name == "template") return RecognizerKind::templates;
  if (name == "combined") return RecognizerKind::combined;
  if (name == "protractor") return RecognizerKind::protractor;
  throw std::runtime_error("--recognizer: unknown recognizer " + name);
}

}  // namespace

int run_gestures_train(const GesturesTrainOptions& options) {
  std::vector<LabelledStroke> strokes;
  for (const std::string& path : options.data_paths) {
    if (!is_recorded_session(path)) {
      std::vector<LabelledStroke> read = read_all({path});
      if (read.empty()) throw std::runtime_error(path + ": holds no labelled strokes to train on");
      append(strokes, std::move(read));
      continue;
    }
    if (options.classes.empty() || options.per_class == 0)
      throw std::runtime_error(path + ": a recorded session needs --classes and --per-class to say what its strokes are");
    append(strokes, read_session(path, make_gesture_drawing_plan(options.classes, options.per_class)));
  }
  const GestureSet set = train_gesture_set(strokes);
  save_gesture_set(set, options.out_path);
  std::printf("trained %zu classes from %zu strokes into %s\n", set.class_names.size(), strokes.size(), options.out_path.c_str());
  return 0;
}

int run_gestures_classify(const GesturesClassifyOptions& options) {
  const GestureSet set = open_gesture_set(options.set_path);
  const std::vector<LabelledStroke> strokes = read_labelled_strokes(options.stroke_path, false);
  std::size_t accepted = 0;
  for (const LabelledStroke& s : strokes) {
    const Recognition r = recognize(set.recognizer, s.points, RecognizerKind::combined);
    const Recognition rubine = recognize(set.recognizer, s.points, RecognizerKind::rubine);
    if (r.accepted) ++accepted;
    const nlohmann::json line = {{"gesture", set.class_names[r.best]}, {"accepted", r.accepted}, {"score", r.score},
                                 {"rubine_probability", rubine.score}};
    std::printf("%s\n", line.dump().c_str());
  }
  std::fprintf(stderr, "classified %zu strokes, %zu accepted\n", strokes.size(), accepted);
  return 0;
}

int run_gestures_eval(const GesturesEvalOptions& options) {
  const std::vector<LabelledStroke> strokes = read_all({options.data_dir});
  EvalOptions eval;
  eval.k = options.k;
  eval.splits = options.splits;
  eval.seed = options.seed;
  eval.kind = kind_of(options.recognizer);
  eval.reject = options.reject;
  eval.unseen = options.unseen;
  eval.partial = options.partial;
  const EvalResult result = evaluate(strokes, eval);
  if (options.json) {
    nlohmann::json out = {{"k", options.k}, {"recognizer", options.recognizer}, {"splits", options.splits},
                          {"seed", options.seed}, {"trials", result.trials}, {"accuracy", result.accuracy()},
                          {"rejected", result.rejection_rate()}};
    if (options.unseen) out["unseen_rejected"] = result.unseen_rejection_rate();
    nlohmann::json pairs = nlohmann::json::array();
    for (std::size_t i = 0; i < result.confusions.size() && i < 5; ++i)
      pairs.push_back({{"truth", result.confusions[i].truth}, {"chosen", result.confusions[i].chosen}, {"count", result.confusions[i].count}});
    out["confused"] = pairs;
    std::printf("%s\n", out.dump().c_str());
    return 0;
  }
  std::printf("%s, k = %zu, %zu splits: accuracy %.2f%%, rejected %.2f%% of %zu test strokes\n", options.recognizer.c_str(),
              options.k, options.splits, 100.0 * result.accuracy(), 100.0 * result.rejection_rate(), result.trials);
  if (options.unseen)
    std::printf("unseen classes: %.2f%% of %zu strokes rejected\n", 100.0 * result.unseen_rejection_rate(), result.unseen_trials);
  for (std::size_t i = 0; i < result.confusions.size() && i < 5; ++i)
    std::printf("  %s taken for %s: %zu\n", result.confusions[i].truth.c_str(), result.confusions[i].chosen.c_str(),
                result.confusions[i].count);
  return 0;
}

}  // namespace sks::game
