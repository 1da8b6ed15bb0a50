#pragma once
// One reader of untrusted JSON for every file the program opens with nlohmann's tree (contour
// documents, gesture sets, the sketchstage extras in glTF scenes): each value is checked as it is
// read, and a fault throws Error("NAME: /json/pointer: what is wrong"), NAME the file.
// Sizes and value counts are checked before a tree is built (json_position.hpp's json_over_limits).

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>

namespace sks {

template <class Json, class Error>
class CheckedJson {
 public:
  explicit CheckedJson(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw Error(name_ + ": " + (pointer.empty() ? "/" : pointer) + ": " + what);
  }

  // A member that must be there.
  const Json& member(const Json& object, const std::string& pointer, const char* key) const {
    if (!object.is_object()) fail(pointer, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(pointer + "/" + key, "missing");
    return *it;
  }

  // A member that may be absent (nullptr) and is an object where it is there.
  const Json* optional_object(const Json& parent, const std::string& pointer, const char* key) const {
    const auto it = parent.find(key);
    if (it == parent.end()) return nullptr;
    if (!it->is_object()) fail(pointer + "/" + key, "expected an object");
    return &*it;
  }

  const Json& array(const Json& value, const std::string& pointer, std::size_t least, std::size_t most) const {
    if (!value.is_array()) fail(pointer, "expected an array");
    if (value.size() < least || value.size() > most)
      fail(pointer, least == 0 ? "more than " + std::to_string(most) + " entries"
                               : "expected " + std::to_string(least) + " to " + std::to_string(most) + " entries");
    return value;
  }

  double number(const Json& value, const std::string& pointer) const {
    if (!value.is_number()) fail(pointer, "expected a number");
    const double v = value.template get<double>();
    if (!std::isfinite(v)) fail(pointer, "not finite");
    return v;
  }

  double number_in(const Json& value, const std::string& pointer, double lo, double hi) const {
    if (!value.is_number()) fail(pointer, "expected a number");
    const double v = value.template get<double>();
    if (!(std::isfinite(v) && v >= lo && v <= hi)) fail(pointer, "value " + value.dump() + " is outside " + text(lo) + " to " + text(hi));
    return v;
  }

  // The member's number, range-checked; `fallback` where it is absent.
  double optional_number_in(const Json& object, const std::string& pointer, const char* key, double lo, double hi, double fallback) const {
    const auto it = object.find(key);
    return it == object.end() ? fallback : number_in(*it, pointer + "/" + key, lo, hi);
  }

  std::int64_t integer_in(const Json& value, const std::string& pointer, std::int64_t lo, std::int64_t hi) const {
    if (!value.is_number_integer()) fail(pointer, "expected an integer");
    const std::int64_t v = value.template get<std::int64_t>();
    if (v < lo || v > hi) fail(pointer, "value " + std::to_string(v) + " is outside " + std::to_string(lo) + " to " + std::to_string(hi));
    return v;
  }

 private:
  static std::string text(double v) {
    char out[32];
    std::snprintf(out, sizeof out, "%g", v);
    return out;
  }

  std::string name_;
};

}  // namespace sks
