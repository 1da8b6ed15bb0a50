// Frame times of the demo site as a presenter sees it: the camera orbiting the site (every frame
// a new view, the shadow map cached as it is while nothing deforms), drawn off-screen by the
// chosen GL and finished before the clock stops. Prints frames per second and the median and 99th
// percentile frame times. tools/bench/gpu_frames.sh runs it on a GPU server.
//
//   sketchstage_frame_times [--gl auto|egl|osmesa] [--size WxH] [--shadow-map N] [--msaa N]
//                           [--style shaded|outlined|sketch] [--frames N]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "components/presentation_camera.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "game/presentation/scene/scene_setup.hpp"
#include "systems/render/scene_renderer.hpp"

namespace {

using namespace sks;

struct Options {
  platform::HeadlessGl gl = platform::HeadlessGl::automatic;
  int width = 1920;
  int height = 1080;
  int shadow_map = 4096;
  int samples = 4;
  DrawingStyle style = DrawingStyle::outlined;
  int frames = 600;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr, "sketchstage_frame_times: %s\nusage: sketchstage_frame_times [--gl auto|egl|osmesa] [--size WxH] "
               "[--shadow-map N] [--msaa N] [--style shaded|outlined|sketch] [--frames N]\n", why);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) usage(("no value after " + flag).c_str());
    const std::string value = argv[++i];
    if (flag == "--gl") {
      if (value == "egl") o.gl = platform::HeadlessGl::egl;
      else if (value == "osmesa") o.gl = platform::HeadlessGl::osmesa;
      else if (value != "auto") usage("--gl is auto, egl or osmesa");
    } else if (flag == "--size") {
      if (std::sscanf(value.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 16 || o.height < 16) usage("--size is WxH");
    } else if (flag == "--shadow-map") {
      o.shadow_map = std::atoi(value.c_str());
    } else if (flag == "--msaa") {
      o.samples = std::atoi(value.c_str());
    } else if (flag == "--frames") {
      o.frames = std::atoi(value.c_str());
      if (o.frames < 10) usage("--frames is at least 10");
    } else if (flag == "--style") {
      o.style = value == "sketch" ? DrawingStyle::sketch : value == "shaded" ? DrawingStyle::shaded : DrawingStyle::outlined;
    } else {
      usage(("unknown option " + flag).c_str());
    }
  }
  return o;
}

// Around the site at 120 m, 60 m up, a full turn over the run.
PresentationCamera orbit(int frame, int frames) {
  const float angle = 6.2831853f * static_cast<float>(frame) / static_cast<float>(frames);
  PresentationCamera camera;
  camera.position = {160.0f * std::sin(angle), 60.0f, 160.0f * std::cos(angle)};
  camera.orientation = glm::quatLookAt(glm::normalize(glm::vec3(0, 20, 0) - camera.position), glm::vec3(0, 1, 0));
  return camera;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    platform::HeadlessContext context({o.width, o.height, 24, 8, o.samples, o.gl});
    ecs::World world;
    game::add_scene_to_world(world, game::load_presentation_scene(SKETCHSTAGE_SOURCE_DIR "/assets/scenes/demo_site.gltf"));
    render::SceneRenderer renderer(context.gl(), o.shadow_map);
    render::SceneRenderOptions options;
    options.style = o.style;
    options.camera = orbit(0, o.frames);
    renderer.render(world, o.width, o.height, options);  // uploads, textures and the shadow map
    context.gl().Finish();
    std::vector<double> ms;
    ms.reserve(static_cast<std::size_t>(o.frames));
    const auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < o.frames; ++f) {
      const auto before = std::chrono::steady_clock::now();
      options.camera = orbit(f, o.frames);
      renderer.render(world, o.width, o.height, options);
      context.gl().Finish();
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before).count());
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::sort(ms.begin(), ms.end());
    const auto at = [&](double share) { return ms[std::min(ms.size() - 1, static_cast<std::size_t>(share * static_cast<double>(ms.size())))]; };
    std::printf("%d frames at %dx%d, %s, MSAA %dx, shadow map %d, by %s: %.1f frames per second, p50 %.2f ms, p99 %.2f ms\n",
                o.frames, o.width, o.height, style_name(o.style), context.samples(), o.shadow_map, context.description().c_str(),
                static_cast<double>(o.frames) / seconds, at(0.5), at(0.99));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sketchstage_frame_times: %s\n", e.what());
    return 1;
  }
}
