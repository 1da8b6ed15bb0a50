#pragma once
// Warnings about a glTF file's JSON, each "file: /pointer: what", for the checks of what the
// presentation does not read (unread_checks.hpp, rig_checks.hpp).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/gltf/json_access.hpp"

namespace sks::gltf {

class Warner {
 public:
  Warner(const std::string& file, std::vector<std::string>& warnings) : file_(file), warnings_(warnings) {}
  void operator()(const std::string& pointer, const std::string& what) const {
    warnings_.push_back(file_ + ": " + pointer + ": " + what);
  }

 private:
  const std::string& file_;
  std::vector<std::string>& warnings_;
};

// An index member that is present must name an existing item of `root`'s `array`.
inline void check_reference(const nlohmann::json& object, const char* key, const nlohmann::json& root, const char* array,
                            const std::string& at, const Warner& warn) {
  const nlohmann::json* v = json_access::member(object, key);
  if (v == nullptr) return;
  const std::optional<std::size_t> i = json_access::index(v);
  if (!i || *i >= json_access::count(root, array))
    warn(at + "/" + key, "refers to " + std::string(array) + " " + v->dump() + ", which does not exist");
}

inline void require(const nlohmann::json& object, const char* key, const std::string& at, const Warner& warn) {
  if (json_access::member(object, key) == nullptr) warn(at, std::string("has no ") + key + ", which glTF requires");
}

}  // namespace sks::gltf
