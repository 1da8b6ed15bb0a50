#include <cstdio>

#include "game/commands/commands.hpp"
#include "game/scene/presentation_scene.hpp"

namespace sks::game {

int run_scene_check(const std::string& path) {
  const PresentationScene scene = load_presentation_scene(path);
  std::printf("%s: %s\n", path.c_str(), scene_summary(scene).c_str());
  return 0;
}

}  // namespace sks::game
