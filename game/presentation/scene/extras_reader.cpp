#include "game/presentation/scene/extras_reader.hpp"

namespace sks::game {

nlohmann::ordered_json parse_extras(const std::string& extras_json) {
  return extras_json.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json::parse(extras_json);
}

}  // namespace sks::game
