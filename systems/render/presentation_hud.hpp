#pragma once
// What the presentation's HUD line says, read from components only: the state, the selected
// building, the viewpoint the camera is at or moving to, and the last result the dispatch gave
// (PresentationMode::feedback) until the next stroke starts or feedback_shown_ticks have passed.

#include <cstdint>
#include <string>

#include "engine/ecs/world.hpp"

namespace sks::render {

inline constexpr std::uint32_t feedback_shown_ticks = 4 * 60;

std::string presentation_hud_line(const ecs::World& world);

}  // namespace sks::render
