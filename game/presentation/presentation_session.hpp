#pragma once
// The presentation session (seed 001): a site of buildings from glTF, the presenter's pen strokes
// recognised as gestures, buildings easing into their deformations and the camera walking between
// viewpoints. Its components and its systems in order.
//
// A recorded presentation names its scene file and that file's content hash in the journal
// header, so that a replay starts from the same site or says why it cannot.

#include <cstdint>
#include <filesystem>
#include <string>

#include "engine/journal/journal_format.hpp"
#include "engine/sim/simulation.hpp"
#include "game/presentation/scene/presentation_scene.hpp"

namespace sks::game {

inline constexpr const char* presentation_mode = "presentation";

// The shipped gesture set the presentation recognises strokes with, as JSON text.
std::string presentation_gesture_set_text();

// `gestures_json`: a gesture set (empty: strokes are not recognised).
Simulation make_presentation_simulation(std::uint64_t seed, const PresentationScene& scene, const std::string& gestures_json);

// The loaded scene with each building's deformation and importance as the World has them now,
// to save with save_presentation_scene.
PresentationScene presented_scene(const PresentationScene& loaded, const ecs::World& world);

// The journal header of a presentation of `scene_path`: mode, absolute scene path, content hash.
journal::JournalHeader presentation_journal_header(const std::filesystem::path& scene_path, std::uint64_t seed);

// The simulation a presentation journal starts from. Throws std::runtime_error naming the journal
// when its scene file is missing or no longer the one recorded.
Simulation presentation_simulation_for(const journal::JournalHeader& header, const std::string& journal_path);

}  // namespace sks::game
