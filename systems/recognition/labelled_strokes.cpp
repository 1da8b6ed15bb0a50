#include "systems/recognition/labelled_strokes.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"

namespace sks::recognition {

namespace {

using nlohmann::json;

constexpr std::size_t max_points = 100000;
constexpr double max_coordinate = 1.0e6;
constexpr std::size_t max_name_bytes = 256;
// A line holds one stroke: its points at up to 80 bytes each as JSON ("[-123456.789012,...]"),
// and its names. Anything longer is refused before it is parsed, so that a line costs at most a
// small multiple of its length in memory (a DOM of 13 million points took 2.2 GB).
constexpr std::size_t max_line_bytes = max_points * 80 + 64 * 1024;

// Before parsing: a line too long for one stroke, or with more arrays than points allow.
void check_line_bounds(std::string_view line, const std::string& where) {
  if (line.size() > max_line_bytes)
    throw GestureFileError(where + "a line of " + std::to_string(line.size()) + " bytes; a stroke takes at most " +
                           std::to_string(max_line_bytes));
  if (static_cast<std::size_t>(std::count(line.begin(), line.end(), '[')) > max_points + 1)
    throw GestureFileError(where + "more than " + std::to_string(max_points) + " points");
}

StrokePoints parse_points(const json& value, const std::string& where) {
  if (!value.is_array()) throw GestureFileError(where + "\"points\" is not an array");
  if (value.empty()) throw GestureFileError(where + "\"points\" is empty");
  if (value.size() > max_points) throw GestureFileError(where + "more than " + std::to_string(max_points) + " points");
  StrokePoints points;
  points.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const json& p = value[i];
    const std::string at = where + "point " + std::to_string(i) + ": ";
    if (!p.is_array() || p.size() != 3) throw GestureFileError(at + "expected [x, y, t_ms]");
    double v[3];
    for (std::size_t j = 0; j < 3; ++j) {
      if (!p[j].is_number()) throw GestureFileError(at + "expected numbers");
      v[j] = p[j].get<double>();
      if (!std::isfinite(v[j]) || std::fabs(v[j]) > max_coordinate) throw GestureFileError(at + "value out of range");
    }
    if (!points.empty() && v[2] < points.back().t_ms) throw GestureFileError(at + "time goes backwards");
    points.push_back({v[0], v[1], v[2]});
  }
  return points;
}

std::string optional_string(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) return {};
  if (!it->is_string()) throw GestureFileError(where + "\"" + key + "\" is not a string");
  if (it->get_ref<const std::string&>().size() > max_name_bytes)
    throw GestureFileError(where + "\"" + key + "\" of " + std::to_string(it->get_ref<const std::string&>().size()) +
                           " bytes; at most " + std::to_string(max_name_bytes));
  return it->get<std::string>();
}

}  // namespace

std::vector<LabelledStroke> parse_labelled_strokes(std::string_view text, const std::string& name, bool require_label) {
  std::vector<LabelledStroke> strokes;
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (std::all_of(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; })) continue;
    const std::string where = name + ":" + std::to_string(line_number) + ": ";
    check_line_bounds(line, where);
    const json object = json::parse(line.begin(), line.end(), nullptr, false);
    if (object.is_discarded()) throw GestureFileError(where + "not valid JSON");
    if (!object.is_object()) throw GestureFileError(where + "expected a JSON object");
    LabelledStroke s;
    s.gesture = optional_string(object, "gesture", where);
    if (require_label && s.gesture.empty()) throw GestureFileError(where + "no \"gesture\" name");
    s.subject = optional_string(object, "subject", where);
    s.speed = optional_string(object, "speed", where);
    const std::string timing = optional_string(object, "timing", where);
    if (!timing.empty() && timing != "recorded" && timing != "generated")
      throw GestureFileError(where + "\"timing\" is \"" + timing + "\": expected \"recorded\" or \"generated\"");
    s.generated_timing = timing == "generated";
    const auto points = object.find("points");
    if (points == object.end()) throw GestureFileError(where + "no \"points\"");
    s.points = parse_points(*points, where);
    strokes.push_back(std::move(s));
  }
  return strokes;
}

std::vector<LabelledStroke> read_labelled_strokes(const std::string& path, bool require_label) {
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return parse_labelled_strokes(text, path, require_label);
}

std::vector<std::string> gesture_files(const std::string& file_or_folder) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(file_or_folder, error)) {
    if (!fs::exists(file_or_folder, error)) throw GestureFileError(file_or_folder + ": no such file or folder");
    return {file_or_folder};
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(file_or_folder, error))
    if (entry.is_regular_file() && entry.path().extension() == ".jsonl") files.push_back(entry.path().string());
  if (error) throw GestureFileError(file_or_folder + ": " + error.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw GestureFileError(file_or_folder + ": no .jsonl files");
  return files;
}

}  // namespace sks::recognition
