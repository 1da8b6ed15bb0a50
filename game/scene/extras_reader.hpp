#pragma once
// Reads values out of a glTF file's `extras` with every fault naming the file and the JSON
// pointer of the value (docs/scene-format.md), for building and site settings alike.

#include <string>

#include <nlohmann/json.hpp>

namespace sks::game {

class ExtrasReader {
 public:
  explicit ExtrasReader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const;

  // The member's number, range-checked; `fallback` when absent.
  double number(const nlohmann::ordered_json& object, const std::string& at, const char* name, double lo, double hi,
                double fallback) const;

  // The member `name` of `parent` (at `at`) when it is there, which must be an object.
  const nlohmann::ordered_json* object(const nlohmann::ordered_json& parent, const std::string& at, const char* name) const;

 private:
  const std::string& file_;
};

// An `extras` value as JSON text, parsed; null for empty text.
nlohmann::ordered_json parse_extras(const std::string& extras_json);

}  // namespace sks::game
