#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "engine/ecs/world.hpp"
#include "engine/gfx/float_target.hpp"
#include "engine/gfx/image_io.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/commands/commands.hpp"
#include "game/scene/auto_framing.hpp"
#include "game/scene/presentation_scene.hpp"
#include "game/scene/scene_setup.hpp"
#include "systems/building/building_shape_system.hpp"
#include "systems/render/scene_renderer.hpp"

namespace sks::game {

namespace {

bool is_exr_name(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".exr";
}

// The index of --viewpoint in `scene`, by number or name; "auto" puts the framed viewpoints in
// place of the file's cameras.
std::uint32_t chosen_viewpoint(PresentationScene& scene, const SceneImageOptions& options) {
  if (options.viewpoint == "auto") {
    scene.viewpoints = framing_viewpoints(scene);
    if (scene.viewpoints.empty()) throw std::runtime_error(options.scene_path + ": --viewpoint auto: the scene has nothing to frame");
    return 0;
  }
  const bool digits = !options.viewpoint.empty() && options.viewpoint.size() < 10 &&
                      std::all_of(options.viewpoint.begin(), options.viewpoint.end(), [](char c) { return c >= '0' && c <= '9'; });
  std::uint32_t index = digits ? static_cast<std::uint32_t>(std::stoul(options.viewpoint)) : UINT32_MAX;
  for (std::uint32_t i = 0; !digits && i < scene.viewpoints.size() && index == UINT32_MAX; ++i)
    if (scene.viewpoints[i].name == options.viewpoint) index = i;
  if (index >= scene.viewpoints.size())
    throw std::runtime_error(options.scene_path + ": --viewpoint " + options.viewpoint + ": the scene has " +
                             std::to_string(scene.viewpoints.size()) + " viewpoints" +
                             (scene.viewpoints.empty() ? "" : " (0 to " + std::to_string(scene.viewpoints.size() - 1) + ", a name, or auto)"));
  return index;
}

}  // namespace

int run_scene_check(const std::string& path) {
  const PresentationScene scene = load_presentation_scene(path);
  std::printf("%s: %s\n", path.c_str(), scene_summary(scene).c_str());
  return 0;
}

// Always off-screen (OSMesa), like `replay --headless`: one picture needs no window, and llvmpipe
// gives the same pixels on every machine, display or not.
int run_scene_render(const SceneImageOptions& options) {
  PresentationScene scene = load_presentation_scene(options.scene_path);
  const std::uint32_t viewpoint = chosen_viewpoint(scene, options);
  ecs::World world;
  add_scene_to_world(world, scene);
  systems::shape_buildings(world);  // the buildings as the file's deformations shape them
  platform::HeadlessContext context({options.width, options.height});
  context.make_current();
  render::SceneRenderer renderer(context.gl());
  render::SceneRenderOptions render_options;
  render_options.shadows = !options.no_shadows;
  render_options.viewpoint = viewpoint;
  const bool exr = is_exr_name(options.out_path);
  if (exr) {
    // Linear light into float pixels: an EXR keeps what an 8-bit PNG would clip and round.
    const gfx::FloatTarget target(context.gl(), options.width, options.height);
    target.bind();
    render_options.linear = true;
    renderer.render(world, options.width, options.height, render_options);
    renderer.render_hud_line(options.hud, options.width, options.height);
    const gfx::RgbaFloatImage image = target.read();
    gfx::write_exr(options.out_path, image.width, image.height, image.pixels);
  } else {
    renderer.render(world, options.width, options.height, render_options);
    renderer.render_hud_line(options.hud, options.width, options.height);
    const gfx::Rgba8Image image = context.read_pixels();
    gfx::write_png(options.out_path, image.width, image.height, image.pixels);
  }
  std::printf("%s: viewpoint %u '%s' rendered %dx%d to %s (%s)\n", options.scene_path.c_str(), viewpoint,
              scene.viewpoints[viewpoint].name.c_str(), options.width, options.height,
              options.out_path.c_str(), exr ? "OpenEXR, linear float" : "PNG, sRGB");
  return 0;
}

}  // namespace sks::game
