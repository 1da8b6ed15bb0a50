#pragma once
// Small components for the ECS tests.

#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>

namespace sks::test {

struct Position {
  static constexpr std::uint16_t component_id = 100;
  static constexpr const char* component_name = "Position";
  glm::vec2 value{0.0f};
  static constexpr auto fields() { return std::make_tuple(&Position::value); }
};

struct Velocity {
  static constexpr std::uint16_t component_id = 101;
  static constexpr const char* component_name = "Velocity";
  glm::vec2 value{0.0f};
  static constexpr auto fields() { return std::make_tuple(&Velocity::value); }
};

struct Label {
  static constexpr std::uint16_t component_id = 102;
  static constexpr const char* component_name = "Label";
  std::string text;
  std::vector<int> numbers;
  static constexpr auto fields() { return std::make_tuple(&Label::text, &Label::numbers); }
};

// Same id as Position: registering both in one World is a programming error.
struct PositionImpostor {
  static constexpr std::uint16_t component_id = 100;
  static constexpr const char* component_name = "PositionImpostor";
  int value = 0;
  static constexpr auto fields() { return std::make_tuple(&PositionImpostor::value); }
};

}  // namespace sks::test
