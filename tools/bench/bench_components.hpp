#pragma once
// The components of the classic ECS benchmark (abeimler/ecs_benchmark): two float pairs.

#include <cstdint>
#include <tuple>

#include <glm/vec2.hpp>

namespace sks::bench {

struct Position {
  static constexpr std::uint16_t component_id = 200;
  static constexpr const char* component_name = "Position";
  glm::vec2 value{0.0f};
  static constexpr auto fields() { return std::make_tuple(&Position::value); }
};

struct Velocity {
  static constexpr std::uint16_t component_id = 201;
  static constexpr const char* component_name = "Velocity";
  glm::vec2 value{1.0f, 0.5f};
  static constexpr auto fields() { return std::make_tuple(&Velocity::value); }
};

}  // namespace sks::bench
