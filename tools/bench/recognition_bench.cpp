#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "engine/core/prng.hpp"
#include "systems/recognition/gesture_hint.hpp"
#include "systems/recognition/gesture_recognizer.hpp"
#include "systems/recognition/gesture_set.hpp"
#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::bench {
namespace {

using recognition::StrokePoints;

// 16 classes of 4-corner polylines about 60 points long (the $1 logs' median is 54 to 80), each
// example with its own wobble.
std::vector<std::vector<StrokePoints>> gesture_classes(std::size_t per_class) {
  Prng shapes(5);
  std::vector<std::vector<StrokePoints>> classes(16);
  for (auto& list : classes) {
    std::vector<recognition::test::Corner> corners;
    for (int i = 0; i < 4; ++i) corners.push_back({200.0 * shapes.next_unit_float(), 200.0 * shapes.next_unit_float()});
    for (std::size_t e = 0; e < per_class; ++e) list.push_back(recognition::test::polyline(corners, 20, 4.0, 100 + e));
  }
  return classes;
}

const std::vector<std::string> names = {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "m", "n", "o", "p"};

void classify(benchmark::State& state, recognition::RecognizerKind kind) {
  const auto classes = gesture_classes(static_cast<std::size_t>(state.range(0)));
  const recognition::GestureRecognizer r = recognition::train_recognizer(names, classes);
  const StrokePoints stroke = gesture_classes(1)[7][0];
  for (auto _ : state) benchmark::DoNotOptimize(recognition::recognize(r, stroke, kind));
  state.counters["points"] = static_cast<double>(stroke.size());
}

void BM_ClassifyStrokeRubine(benchmark::State& state) { classify(state, recognition::RecognizerKind::rubine); }
void BM_ClassifyStrokeTemplate(benchmark::State& state) { classify(state, recognition::RecognizerKind::templates); }
void BM_ClassifyStrokeCombined(benchmark::State& state) { classify(state, recognition::RecognizerKind::combined); }
BENCHMARK(BM_ClassifyStrokeRubine)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ClassifyStrokeTemplate)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ClassifyStrokeCombined)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);

// Real strokes: each subject and speed of the development data ($1 logs, ../shared/data/gestures)
// trained on its first 9 strokes per class; every 10th stroke classified in turn (skipped without
// the data).
void BM_ClassifyDevelopmentStroke(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "../shared/data/gestures";
  if (!std::filesystem::is_directory(dir)) {
    state.SkipWithError("no development data at ../shared/data/gestures");
    return;
  }
  std::map<std::string, std::map<std::string, std::vector<StrokePoints>>> cells;
  for (const std::string& file : recognition::gesture_files(dir.string()))
    for (recognition::LabelledStroke& s : recognition::read_labelled_strokes(file)) cells[s.subject + s.speed][s.gesture].push_back(std::move(s.points));
  std::vector<std::pair<recognition::GestureRecognizer, std::vector<StrokePoints>>> cases;
  for (auto& [cell, classes] : cells) {
    std::vector<std::string> class_names;
    std::vector<std::vector<StrokePoints>> training;
    std::vector<StrokePoints> tests;
    for (auto& [name, strokes] : classes) {
      class_names.push_back(name);
      tests.push_back(strokes.back());
      training.emplace_back(strokes.begin(), strokes.end() - 1);
    }
    cases.emplace_back(recognition::train_recognizer(class_names, training), std::move(tests));
  }
  std::size_t next = 0;
  for (auto _ : state) {
    const auto& [recognizer, tests] = cases[(next / 16) % cases.size()];
    benchmark::DoNotOptimize(recognition::recognize(recognizer, tests[next % tests.size()], recognition::RecognizerKind::combined));
    ++next;
  }
}
BENCHMARK(BM_ClassifyDevelopmentStroke)->Unit(benchmark::kMicrosecond);

// The shipped presentation set (8 classes of 12 examples) on an upward stroke.
void BM_ClassifyPresentationStroke(benchmark::State& state) {
  const recognition::GestureSet set = recognition::open_gesture_set(std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/gestures/presentation.json");
  const StrokePoints up = recognition::test::polyline({{400, 500}, {404, 380}, {402, 260}}, 20, 1.0, 3);
  for (auto _ : state) benchmark::DoNotOptimize(recognition::recognize(set.recognizer, up, recognition::RecognizerKind::combined));
}
BENCHMARK(BM_ClassifyPresentationStroke)->Unit(benchmark::kMicrosecond);

// The hint while drawing: a half-drawn stroke against every template cut at nine lengths.
void BM_DrawingHint(benchmark::State& state) {
  const auto classes = gesture_classes(static_cast<std::size_t>(state.range(0)));
  const recognition::GestureRecognizer r = recognition::train_recognizer(names, classes);
  const recognition::PrefixModel hints = recognition::train_prefixes(classes, r.templates);
  const StrokePoints partial = recognition::stroke_prefix(gesture_classes(1)[7][0], 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(recognition::hint_for_partial_stroke(hints, partial));
}
BENCHMARK(BM_DrawingHint)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond);

// Preparing the hints of a set: every example cut at nine lengths.
void BM_TrainDrawingHints(benchmark::State& state) {
  const auto classes = gesture_classes(static_cast<std::size_t>(state.range(0)));
  const recognition::GestureRecognizer r = recognition::train_recognizer(names, classes);
  for (auto _ : state) benchmark::DoNotOptimize(recognition::train_prefixes(classes, r.templates));
}
BENCHMARK(BM_TrainDrawingHints)->Arg(10)->Unit(benchmark::kMillisecond);

// Training a recognizer of 16 classes: Rubine, the templates, and the leave-one-out fusion weight.
void BM_TrainGestureSet(benchmark::State& state) {
  const auto classes = gesture_classes(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(recognition::train_recognizer(names, classes));
}
BENCHMARK(BM_TrainGestureSet)->Arg(2)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench
