#pragma once
// Paths and helpers shared by the game tests.

#include <string>

#include "engine/input/script.hpp"
#include "game/draw/drawing_session.hpp"

namespace sks::test {

inline std::string demo_script_path() { return std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scripts/demo.txt"; }

inline input::InputTrack demo_track() { return input::load_script(demo_script_path(), game::tick_rate); }

}  // namespace sks::test
