#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/site_clock.hpp"
#include "engine/ecs/world.hpp"
#include "engine/gfx/float_target.hpp"
#include "engine/gfx/image_io.hpp"
#include "engine/gfx/multisample_target.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/anti_aliasing.hpp"
#include "game/commands/commands.hpp"
#include "game/presentation/scene/auto_framing.hpp"
#include "game/presentation/scene/scene_notices.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "game/presentation/scene/scene_setup.hpp"
#include "systems/building/building_shape_system.hpp"
#include "systems/render/scene_renderer.hpp"
#include "engine/core/civil_time.hpp"
#include "systems/sun/solar_position.hpp"
#include "systems/sun/sun_clock_system.hpp"

namespace sks::game {

namespace {

bool is_exr_name(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".exr";
}

// The index of --viewpoint in `scene`, by number or name; "auto" (the framed overview) or a framed
// viewpoint's name the file does not use puts the framed viewpoints in place of the file's cameras.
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
  if (!digits && index == UINT32_MAX) {
    // A framed viewpoint's name ("back") frames any scene.
    std::vector<Viewpoint> framed = framing_viewpoints(scene);
    for (std::uint32_t i = 0; i < framed.size() && index == UINT32_MAX; ++i)
      if (framed[i].name == options.viewpoint) index = i;
    if (index != UINT32_MAX) scene.viewpoints = std::move(framed);
  }
  if (index >= scene.viewpoints.size())
    throw std::runtime_error(options.scene_path + ": --viewpoint " + options.viewpoint + ": the scene has " +
                             std::to_string(scene.viewpoints.size()) + " viewpoints" +
                             (scene.viewpoints.empty() ? "" : " (0 to " + std::to_string(scene.viewpoints.size() - 1) + ", a name, or auto)"));
  return index;
}

// Sets the world's SiteClock from --sun and the place flags over the scene's own site, and puts
// the Sun where that clock says (systems/sun). Refused where no place is known, or where --sun
// asks for a time when the sun is down (a site's own night time renders dark).
std::optional<sun::SolarPosition> place_sun(ecs::World& world, const SceneImageOptions& options) {
  SiteClock& clock = world.singleton<SiteClock>();
  const bool asked = !options.sun_time.empty();
  if (asked) {
    if (!clock.located && !(options.latitude_deg && options.longitude_deg))
      throw std::runtime_error(options.scene_path + ": --sun " + options.sun_time +
                               ": the scene does not say where it is: give --lat and --lon (or extras.sketchstage.site on the scene)");
    if (options.latitude_deg) clock.latitude_deg = *options.latitude_deg;
    if (options.longitude_deg) clock.longitude_deg = *options.longitude_deg;
    if (!clock.located) clock.utc_offset_hours = std::round(clock.longitude_deg / 15.0);
    if (options.utc_offset_hours) clock.utc_offset_hours = *options.utc_offset_hours;
    if (options.north_deg) clock.north_deg = *options.north_deg;
    clock.located = true;
    try {
      systems::set_site_time(clock, parse_civil_time(options.sun_time));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("--sun " + std::string(e.what()));
    }
  }
  const std::optional<sun::SolarPosition> position = systems::place_sun_by_clock(world);
  if (position && asked && position->elevation_deg <= 0.0) {
    char why[96];
    std::snprintf(why, sizeof why, "the sun is down then (%.1f degrees below the horizon)", -position->elevation_deg);
    throw std::runtime_error(options.scene_path + ": --sun " + options.sun_time + ": " + why);
  }
  return position;
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

// Every distinct image the scene's materials use, decoded as a renderer would: a check reports
// what a render would only find when it draws.
std::vector<std::string> image_faults(const PresentationScene& scene, std::size_t& decoded) {
  std::vector<std::string> faults;
  std::set<std::uint64_t> seen;
  const auto check = [&](const SurfaceTexture& texture) {
    if (texture.image == nullptr || !seen.insert(texture.image_hash).second) return;
    try {
      gfx::decode_image_rgba8(texture.image->bytes, texture.image->name);
      ++decoded;
    } catch (const std::runtime_error& e) {
      faults.push_back(std::string(e.what()) + "; drawn without it");
    }
  };
  const auto check_mesh = [&](const SceneMesh& mesh) {
    for (const SurfacePart& part : mesh.geometry().parts) {
      check(part.material.base_color_texture);
      check(part.material.emissive_texture);
      check(part.material.normal_texture);
    }
  };
  for (const SceneBuilding& b : scene.buildings) check_mesh(b.mesh);
  for (const SceneScenery& s : scene.scenery) check_mesh(s.mesh);
  return faults;
}

}  // namespace

int run_scene_check(const std::string& path) {
  const PresentationScene scene = load_presentation_scene(path);
  print_scene_warnings(scene, path);
  std::size_t decoded = 0;
  print_warnings(image_faults(scene, decoded));
  std::printf("%s: %s, %zu %s\n", path.c_str(), scene_summary(scene).c_str(), decoded, decoded == 1 ? "texture" : "textures");
  return 0;
}

// Always off-screen (OSMesa), like `replay --headless`: one picture needs no window, and llvmpipe
// gives the same pixels on every machine, display or not.
int run_scene_render(const SceneImageOptions& options) {
  PresentationScene scene = load_presentation_scene(options.scene_path);
  print_scene_warnings(scene, options.scene_path);
  const std::uint32_t viewpoint = chosen_viewpoint(scene, options);
  ecs::World world;
  add_scene_to_world(world, scene);
  const std::optional<sun::SolarPosition> sun_position = place_sun(world, options);
  systems::shape_buildings(world);  // the buildings as the file's deformations shape them
  platform::HeadlessContext context({options.width, options.height, 24, 8, frame_samples(options.msaa), options.gl});
  context.make_current();
  render::SceneRenderer renderer(context.gl());
  render::SceneRenderOptions render_options;
  render_options.shadows = !options.no_shadows;
  render_options.viewpoint = viewpoint;
  render_options.style = options.style;
  const bool exr = is_exr_name(options.out_path);
  if (exr) {
    // Linear light into float pixels: an EXR keeps what an 8-bit PNG would clip and round.
    const gfx::FloatTarget target(context.gl(), options.width, options.height);
    std::optional<gfx::MultisampleTarget> samples;  // the same anti-aliasing as a PNG's
    if (context.samples() > 1) samples.emplace(context.gl(), options.width, options.height, context.samples(), GL_RGBA32F);
    if (samples) samples->bind();
    else target.bind();
    render_options.linear = true;
    renderer.render(world, options.width, options.height, render_options);
    renderer.render_hud_line(options.hud, options.width, options.height);
    if (samples) samples->resolve_into(target.framebuffer());
    const gfx::RgbaFloatImage image = target.read();
    gfx::write_exr(options.out_path, image.width, image.height, image.pixels);
  } else {
    renderer.render(world, options.width, options.height, render_options);
    renderer.render_hud_line(options.hud, options.width, options.height);
    const gfx::Rgba8Image image = context.read_pixels();
    gfx::write_png(options.out_path, image.width, image.height, image.pixels);
  }
  print_warnings(renderer.take_warnings());
  std::printf("%s: viewpoint %u '%s' rendered %dx%d to %s (%s) by %s\n", options.scene_path.c_str(), viewpoint,
              scene.viewpoints[viewpoint].name.c_str(), options.width, options.height, options.out_path.c_str(),
              exr ? "OpenEXR, linear float" : "PNG, sRGB", context.description().c_str());
  if (sun_position) {
    std::printf("%s: the sun at %s: azimuth %.2f degrees from north, elevation %.2f\n", options.scene_path.c_str(),
                civil_time_text(systems::site_time(*world.read_singleton<SiteClock>())).c_str(), sun_position->azimuth_deg, sun_position->elevation_deg);
  }
  return 0;
}

}  // namespace sks::game
