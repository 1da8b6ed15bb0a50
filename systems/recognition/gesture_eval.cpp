#include "systems/recognition/gesture_eval.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "engine/core/prng.hpp"

namespace sks::recognition {

namespace {

// One subject at one speed: the strokes of each class, classes in name order.
struct Cell {
  std::string name;
  std::vector<std::string> classes;
  std::vector<std::vector<const StrokePoints*>> strokes;
};

std::vector<Cell> cells_of(const std::vector<LabelledStroke>& strokes) {
  std::map<std::pair<std::string, std::string>, std::map<std::string, std::vector<const StrokePoints*>>> grouped;
  for (const LabelledStroke& s : strokes) grouped[{s.subject, s.speed}][s.gesture].push_back(&s.points);
  std::vector<Cell> cells;
  for (auto& [key, classes] : grouped) {
    Cell cell;
    cell.name = key.first + "/" + key.second;
    for (auto& [name, list] : classes) {
      cell.classes.push_back(name);
      cell.strokes.push_back(std::move(list));
    }
    cells.push_back(std::move(cell));
  }
  return cells;
}

// The first k entries of `order` become a uniform random k-subset (partial Fisher-Yates).
std::vector<std::size_t> shuffled_indices(std::size_t n, std::size_t k, Prng& prng) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = i + prng.next_below(static_cast<std::uint32_t>(n - i));
    std::swap(order[i], order[j]);
  }
  return order;
}

}  // namespace

const char* recognizer_name(RecognizerKind kind) {
  switch (kind) {
    case RecognizerKind::rubine: return "rubine";
    case RecognizerKind::templates: return "template";
    case RecognizerKind::combined: return "combined";
    case RecognizerKind::protractor: return "protractor";
  }
  return "?";
}

EvalResult evaluate(const std::vector<LabelledStroke>& strokes, const EvalOptions& options) {
  EvalResult result;
  std::map<std::pair<std::string, std::string>, std::size_t> confusions;
  const std::vector<Cell> cells = cells_of(strokes);
  for (std::size_t ci = 0; ci < cells.size(); ++ci) {
    const Cell& cell = cells[ci];
    for (std::size_t c = 0; c < cell.classes.size(); ++c)
      if (cell.strokes[c].size() <= options.k)
        throw GestureFileError(cell.name + ": class " + cell.classes[c] + " has " + std::to_string(cell.strokes[c].size()) +
                               " strokes, not more than k = " + std::to_string(options.k));
    for (std::size_t split = 0; split < options.splits; ++split) {
      // One stream per cell, k and split: the splits do not depend on the recognizer or the order of runs.
      Prng prng(options.seed, (static_cast<std::uint64_t>(ci) << 40) ^ (static_cast<std::uint64_t>(options.k) << 20) ^ split);
      std::vector<std::vector<std::size_t>> orders;
      std::vector<std::vector<StrokePoints>> training(cell.classes.size());
      for (std::size_t c = 0; c < cell.classes.size(); ++c) {
        orders.push_back(shuffled_indices(cell.strokes[c].size(), options.k, prng));
        for (std::size_t i = 0; i < options.k; ++i) training[c].push_back(*cell.strokes[c][orders[c][i]]);
      }
      const GestureRecognizer recognizer = train_recognizer(cell.classes, training);
      const PrefixModel hints = options.partial > 0.0 ? train_prefixes(training, recognizer.templates) : PrefixModel{};
      for (std::size_t c = 0; c < cell.classes.size(); ++c)
        for (std::size_t i = options.k; i < orders[c].size(); ++i) {
          const StrokePoints& stroke = *cell.strokes[c][orders[c][i]];
          Recognition r;
          if (options.partial > 0.0) {
            const GestureHint h = hint_for_partial_stroke(hints, stroke_prefix(stroke, options.partial));
            r.best = h.best;
            r.accepted = h.available;
          } else {
            r = recognize(recognizer, stroke, options.kind);
          }
          ++result.trials;
          const bool rejected = options.reject && !r.accepted;
          if (rejected) ++result.rejected;
          if (r.best == c && !rejected) ++result.correct;
          if (r.best != c) ++confusions[{cell.classes[c], cell.classes[r.best]}];
        }
      if (!options.unseen || cell.classes.size() < 2) continue;
      for (std::size_t left_out = 0; left_out < cell.classes.size(); ++left_out) {
        std::vector<std::string> names;
        std::vector<std::vector<StrokePoints>> known;
        for (std::size_t c = 0; c < cell.classes.size(); ++c)
          if (c != left_out) {
            names.push_back(cell.classes[c]);
            known.push_back(training[c]);
          }
        const GestureRecognizer partial = train_recognizer(names, known);
        for (const StrokePoints* s : cell.strokes[left_out]) {
          ++result.unseen_trials;
          if (!recognize(partial, *s, options.kind).accepted) ++result.unseen_rejected;
        }
      }
    }
  }
  for (const auto& [pair, count] : confusions) result.confusions.push_back({pair.first, pair.second, count});
  std::stable_sort(result.confusions.begin(), result.confusions.end(),
                   [](const Confusion& a, const Confusion& b) { return a.count > b.count; });
  return result;
}

}  // namespace sks::recognition
