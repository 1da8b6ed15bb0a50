#include <cstdio>
#include <stdexcept>
#include <string>

#include "engine/ecs/world.hpp"
#include "engine/gfx/image_io.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/commands/commands.hpp"
#include "game/scene/presentation_scene.hpp"
#include "game/scene/scene_setup.hpp"
#include "systems/building/building_shape_system.hpp"
#include "systems/render/scene_renderer.hpp"

namespace sks::game {

int run_scene_check(const std::string& path) {
  const PresentationScene scene = load_presentation_scene(path);
  std::printf("%s: %s\n", path.c_str(), scene_summary(scene).c_str());
  return 0;
}

// Always off-screen (OSMesa), like `replay --headless`: one picture needs no window, and llvmpipe
// gives the same pixels on every machine, display or not.
int run_scene_render(const SceneImageOptions& options) {
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
    throw std::runtime_error("--size must be between 16x16 and 8192x8192");
  const PresentationScene scene = load_presentation_scene(options.scene_path);
  if (options.viewpoint >= scene.viewpoints.size())
    throw std::runtime_error(options.scene_path + ": --viewpoint " + std::to_string(options.viewpoint) +
                             ": the scene has " + std::to_string(scene.viewpoints.size()) + " viewpoints" +
                             (scene.viewpoints.empty() ? "" : " (0 to " + std::to_string(scene.viewpoints.size() - 1) + ")"));
  ecs::World world;
  add_scene_to_world(world, scene);
  systems::shape_buildings(world);  // the buildings as the file's deformations shape them
  platform::HeadlessContext context({options.width, options.height});
  context.make_current();
  render::SceneRenderer renderer(context.gl());
  renderer.render(world, options.width, options.height, {!options.no_shadows, options.viewpoint});
  renderer.render_hud_line(options.hud, options.width, options.height);
  const gfx::Rgba8Image image = context.read_pixels();
  gfx::write_png(options.out_path, image.width, image.height, image.pixels);
  std::printf("%s: viewpoint %u '%s' rendered %dx%d to %s\n", options.scene_path.c_str(), options.viewpoint,
              scene.viewpoints[options.viewpoint].name.c_str(), options.width, options.height,
              options.out_path.c_str());
  return 0;
}

}  // namespace sks::game
