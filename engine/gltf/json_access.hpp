#pragma once
// Reading members of untrusted glTF JSON without exceptions: a member of the wrong type reads as
// absent. For the checks that look at what the presentation does not read.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/json_position.hpp"

namespace sks::gltf::json_access {

inline const nlohmann::json* member(const nlohmann::json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

// A whole number, 0 or more.
inline std::optional<std::size_t> index(const nlohmann::json* v) {
  if (v == nullptr || !v->is_number()) return std::nullopt;
  const double d = v->get<double>();
  if (!(d >= 0.0 && d == std::floor(d) && d < 9007199254740992.0)) return std::nullopt;
  return static_cast<std::size_t>(d);
}

inline std::optional<std::size_t> index(const nlohmann::json& object, const char* key) { return index(member(object, key)); }

inline std::size_t count(const nlohmann::json& root, const char* array) {
  const nlohmann::json* items = member(root, array);
  return items != nullptr && items->is_array() ? items->size() : 0;
}

inline std::string text(const nlohmann::json& object, const char* key) {
  const nlohmann::json* v = member(object, key);
  return v != nullptr && v->is_string() ? v->get<std::string>() : std::string();
}

// RFC 6901: '~' and '/' inside a member name are written ~0 and ~1.
inline std::string escaped(const std::string& name) { return json_pointer_token(name); }

}  // namespace sks::gltf::json_access
