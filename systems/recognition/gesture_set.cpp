#include "systems/recognition/gesture_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/checked_json.hpp"
#include "engine/core/json_position.hpp"

namespace sks::recognition {

namespace {

using nlohmann::json;

constexpr const char* format_name = "sketchstage-gestures";
// Version 2 added the warping steps and units to the trained part; a version 1 set is opened by
// training it again from its examples.
constexpr int format_version = 2;
constexpr int oldest_version = 1;
constexpr std::size_t max_classes = 1000;
constexpr std::size_t max_examples = 10000;
constexpr std::size_t max_points = 100000;
constexpr std::size_t max_name_bytes = 256;
constexpr std::size_t max_set_bytes = std::size_t{64} << 20;
// A JSON tree costs tens of bytes a value whatever the text takes: counted before it is built.
constexpr std::size_t max_set_values = std::size_t{1} << 22;
// Example points: pixels as a pen tablet or screen gives them, and milliseconds into a stroke.
constexpr double max_coordinate = 1.0e6;
constexpr double max_time_ms = 1.0e9;

using Reader = CheckedJson<json, GestureFileError>;

json points_to_json(const StrokePoints& points) {
  json out = json::array();
  for (const StrokePoint& p : points) out.push_back({p.x, p.y, p.t_ms});
  return out;
}

template <typename Array>
Array read_numbers(const Reader& reader, const json& value, const std::string& pointer) {
  Array out{};
  reader.array(value, pointer, out.size(), out.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = reader.number(value[i], pointer + "/" + std::to_string(i));
  return out;
}

RubineModel read_rubine(const Reader& reader, const json& value, const std::string& pointer, std::size_t classes) {
  RubineModel m;
  const json& means = reader.array(reader.member(value, pointer, "means"), pointer + "/means", classes, classes);
  for (std::size_t c = 0; c < classes; ++c) m.means.push_back(read_numbers<FeatureVector>(reader, means[c], pointer + "/means/" + std::to_string(c)));
  const json& counts = reader.array(reader.member(value, pointer, "counts"), pointer + "/counts", classes, classes);
  for (std::size_t c = 0; c < classes; ++c) {
    const std::string at = pointer + "/counts/" + std::to_string(c);
    if (!counts[c].is_number_unsigned() || counts[c].get<std::size_t>() == 0) reader.fail(at, "expected a positive integer");
    m.counts.push_back(counts[c].get<std::size_t>());
  }
  const std::size_t f = rubine_feature_count;
  const json& precision = reader.array(reader.member(value, pointer, "precision"), pointer + "/precision", f * f, f * f);
  for (std::size_t i = 0; i < f * f; ++i) m.precision.values[i] = reader.number(precision[i], pointer + "/precision/" + std::to_string(i));
  for (std::size_t i = 0; i < f; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (m.precision.at(i, j) != m.precision.at(j, i)) reader.fail(pointer + "/precision", "not symmetric");
  m.degrees_of_freedom = reader.number(reader.member(value, pointer, "degrees_of_freedom"), pointer + "/degrees_of_freedom");
  if (m.degrees_of_freedom <= static_cast<double>(f) + 1.0) reader.fail(pointer + "/degrees_of_freedom", "too small");
  compute_evaluators(m);
  return m;
}

TemplateModel read_templates(const Reader& reader, const json& value, const std::string& pointer, std::size_t classes) {
  TemplateModel m;
  m.within_class_distance = reader.number(reader.member(value, pointer, "within_class_distance"), pointer + "/within_class_distance");
  m.within_class_spread = reader.number(reader.member(value, pointer, "within_class_spread"), pointer + "/within_class_spread");
  m.between_class_distance = reader.number(reader.member(value, pointer, "between_class_distance"), pointer + "/between_class_distance");
  m.within_class_warping = reader.number(reader.member(value, pointer, "within_class_warping"), pointer + "/within_class_warping");
  m.between_class_warping = reader.number(reader.member(value, pointer, "between_class_warping"), pointer + "/between_class_warping");
  const json& list = reader.array(reader.member(value, pointer, "classes"), pointer + "/classes", classes, classes);
  for (std::size_t c = 0; c < classes; ++c) {
    const std::string at = pointer + "/classes/" + std::to_string(c);
    TemplateClass tc;
    const json& invariant = reader.member(list[c], at, "rotation_invariant");
    if (!invariant.is_boolean()) reader.fail(at + "/rotation_invariant", "expected true or false");
    tc.rotation_invariant = invariant.get<bool>();
    const json& positions = reader.array(reader.member(list[c], at, "positions"), at + "/positions", 1, max_examples);
    const json& directions = reader.array(reader.member(list[c], at, "directions"), at + "/directions", positions.size(), positions.size());
    const json& steps = reader.array(reader.member(list[c], at, "steps"), at + "/steps", positions.size(), positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
      tc.examples.push_back({read_numbers<TemplateVector>(reader, positions[i], at + "/positions/" + std::to_string(i)),
                             read_numbers<DirectionVector>(reader, directions[i], at + "/directions/" + std::to_string(i)),
                             read_numbers<StepVector>(reader, steps[i], at + "/steps/" + std::to_string(i))});
    m.classes.push_back(std::move(tc));
  }
  return m;
}

}  // namespace

GestureSet train_gesture_set(const std::vector<LabelledStroke>& strokes) {
  std::map<std::string, std::vector<StrokePoints>> by_class;
  for (const LabelledStroke& s : strokes) by_class[s.gesture].push_back(s.points);
  if (by_class.empty()) throw GestureFileError("no strokes to train on");
  const bool timed = std::none_of(strokes.begin(), strokes.end(), [](const LabelledStroke& s) { return s.generated_timing; });
  GestureSet set;
  for (auto& [name, list] : by_class) {
    set.class_names.push_back(name);
    set.examples.push_back(std::move(list));
  }
  set.recognizer = train_recognizer(set.class_names, set.examples, timed);
  set.hints = train_prefixes(set.examples, set.recognizer.templates);
  return set;
}

std::string gesture_set_to_json(const GestureSet& set) {
  json classes = json::array();
  for (std::size_t c = 0; c < set.class_names.size(); ++c) {
    json examples = json::array();
    for (const StrokePoints& s : set.examples[c]) examples.push_back(points_to_json(s));
    classes.push_back({{"name", set.class_names[c]}, {"examples", examples}});
  }
  const RubineModel& r = set.recognizer.rubine;
  json rubine = {{"means", r.means}, {"counts", r.counts}, {"precision", r.precision.values},
                 {"degrees_of_freedom", r.degrees_of_freedom}};
  json template_classes = json::array();
  for (const TemplateClass& c : set.recognizer.templates.classes)
  {
    json positions = json::array(), directions = json::array(), steps = json::array();
    for (const StrokeShape& e : c.examples) {
      positions.push_back(e.positions);
      directions.push_back(e.directions);
      steps.push_back(e.steps);
    }
    template_classes.push_back({{"rotation_invariant", c.rotation_invariant}, {"positions", positions}, {"directions", directions}, {"steps", steps}});
  }
  json templates = {{"within_class_distance", set.recognizer.templates.within_class_distance},
                    {"within_class_spread", set.recognizer.templates.within_class_spread},
                    {"between_class_distance", set.recognizer.templates.between_class_distance},
                    {"within_class_warping", set.recognizer.templates.within_class_warping},
                    {"between_class_warping", set.recognizer.templates.between_class_warping},
                    {"classes", template_classes}};
  json trained = {{"rubine", rubine}, {"templates", templates}, {"fusion_weight", set.recognizer.fusion_weight}};
  json doc = {{"format", format_name}, {"version", format_version}, {"classes", classes},
              {"trained", trained}};
  if (!set.recognizer.examples_timed) doc["example_timing"] = "generated";
  return doc.dump() + "\n";
}

GestureSet parse_gesture_set(std::string_view json_text, const std::string& name) {
  // Refused before it is parsed: a JSON tree takes ten times its text or more.
  if (const std::string fault = json_over_limits(json_text, max_set_bytes, max_set_values, "a gesture set"); !fault.empty())
    throw GestureFileError(name + ": " + fault);
  const Reader reader(name);
  json doc;
  try {
    doc = json::parse(json_text.begin(), json_text.end());
  } catch (const json::parse_error& e) {
    throw GestureFileError(name + ": byte " + std::to_string(e.byte) + ": not valid JSON");
  } catch (const json::exception& e) {
    // A number beyond a double's range, named where it is.
    const std::string fault = number_overflow_fault(json_text, e.what());
    if (fault.empty()) reader.fail("", std::string("not readable JSON: ") + e.what());
    throw GestureFileError(name + ": " + fault);
  }
  const json& format = reader.member(doc, "", "format");
  if (!format.is_string() || format.get<std::string>() != format_name) reader.fail("/format", std::string("expected \"") + format_name + "\"");
  const json& version = reader.member(doc, "", "version");
  if (!version.is_number_integer() || version.get<int>() < oldest_version || version.get<int>() > format_version)
    reader.fail("/version", "unsupported version (this program reads " + std::to_string(oldest_version) + " to " + std::to_string(format_version) + ")");
  const json& classes = reader.array(reader.member(doc, "", "classes"), "/classes", 1, max_classes);
  GestureSet set;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const std::string at = "/classes/" + std::to_string(c);
    const json& class_name = reader.member(classes[c], at, "name");
    if (!class_name.is_string() || class_name.get<std::string>().empty()) reader.fail(at + "/name", "expected a name");
    if (class_name.get<std::string>().size() > max_name_bytes)
      reader.fail(at + "/name", "a name of " + std::to_string(class_name.get<std::string>().size()) + " bytes; at most " +
                                    std::to_string(max_name_bytes));
    for (const std::string& seen : set.class_names)
      if (seen == class_name.get<std::string>()) reader.fail(at + "/name", "a second class named " + seen);
    set.class_names.push_back(class_name.get<std::string>());
    const json& examples = reader.array(reader.member(classes[c], at, "examples"), at + "/examples", 1, max_examples);
    auto& list = set.examples.emplace_back();
    for (std::size_t e = 0; e < examples.size(); ++e) {
      const std::string ep = at + "/examples/" + std::to_string(e);
      const json& points = reader.array(examples[e], ep, 1, max_points);
      StrokePoints stroke;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string pp = ep + "/" + std::to_string(i);
        reader.array(points[i], pp, 3, 3);
        stroke.push_back({reader.number_in(points[i][0], pp + "/0", -max_coordinate, max_coordinate),
                          reader.number_in(points[i][1], pp + "/1", -max_coordinate, max_coordinate),
                          reader.number_in(points[i][2], pp + "/2", -max_time_ms, max_time_ms)});
      }
      list.push_back(std::move(stroke));
    }
  }
  bool timed = true;
  if (const auto timing = doc.find("example_timing"); timing != doc.end()) {
    if (!timing->is_string() || (*timing != "recorded" && *timing != "generated"))
      reader.fail("/example_timing", "expected \"recorded\" or \"generated\"");
    timed = *timing == "recorded";
  }
  const auto trained = doc.find("trained");
  if (trained == doc.end() || version.get<int>() < format_version) {
    set.recognizer = train_recognizer(set.class_names, set.examples, timed);
    set.hints = train_prefixes(set.examples, set.recognizer.templates);
    return set;
  }
  set.recognizer.class_names = set.class_names;
  set.recognizer.rubine = read_rubine(reader, reader.member(*trained, "/trained", "rubine"), "/trained/rubine", classes.size());
  set.recognizer.examples_timed = timed;
  try {
    set.recognizer.rubine_without_time = without_time_features(set.recognizer.rubine);
  } catch (const std::logic_error&) {
    reader.fail("/trained/rubine/precision", "not positive definite");
  }
  set.recognizer.templates = read_templates(reader, reader.member(*trained, "/trained", "templates"), "/trained/templates", classes.size());
  set.recognizer.protractor = train_protractor(set.examples);
  set.hints = train_prefixes(set.examples, set.recognizer.templates);
  // Trained as a proportion (gesture_recognizer.cpp, choose_fusion_weight).
  set.recognizer.fusion_weight = reader.number_in(reader.member(*trained, "/trained", "fusion_weight"), "/trained/fusion_weight", 0.0, 1.0);
  return set;
}

GestureSet open_gesture_set(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  return parse_gesture_set(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

void save_gesture_set(const GestureSet& set, const std::string& path) {
  const std::string text = gesture_set_to_json(set);
  write_file_atomically(path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace sks::recognition
