// Frame time of the demo site at 1280x720 under OSMesa (llvmpipe) with a 2048x2048 shadow map:
// the shadow map cached (the usual frame: geometry and sun unchanged), rendered again every frame
// (a building deforming), no shadows, without textures (the materials' price), and the shadow
// pass alone. Each frame ends in glFinish, so
// real time is the frame's wall time; CPU time is the whole process's (llvmpipe rasterises on its
// own threads), the steadier figure on a shared machine. A written frame (resolved and read back)
// is measured with one and with four samples a pixel.

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "engine/platform/headless_context.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "game/presentation/scene/scene_setup.hpp"
#include "systems/render/scene_renderer.hpp"

namespace sks::bench {
namespace {

constexpr int width = 1280;
constexpr int height = 720;

// The site's parts without their textures and emission, to price the materials.
void strip_textures(game::PresentationScene& scene) {
  std::map<const MeshShape*, std::shared_ptr<const MeshShape>> stripped;
  const auto strip = [&](SceneMesh& mesh) {
    std::shared_ptr<const MeshShape>& plain = stripped[mesh.shape.get()];
    if (plain == nullptr) {
      MeshShape shape = mesh.geometry();
      for (SurfacePart& part : shape.parts) {
        part.material.base_color_texture = {};
        part.material.emissive_texture = {};
        part.material.normal_texture = {};
        part.material.emissive = glm::vec3(0.0f);
      }
      plain = std::make_shared<const MeshShape>(std::move(shape));
    }
    mesh = place_shape(plain, mesh.transform);
  };
  for (game::SceneBuilding& b : scene.buildings) strip(b.mesh);
  for (game::SceneScenery& s : scene.scenery) strip(s.mesh);
}

struct DemoSite {
  explicit DemoSite(int samples = 1, bool textured = true) : context({width, height, 24, 8, samples}), renderer(context.gl()) {
    game::PresentationScene scene = game::load_presentation_scene(SKETCHSTAGE_SOURCE_DIR "/assets/scenes/demo_site.gltf");
    if (!textured) strip_textures(scene);
    game::add_scene_to_world(world, scene);
  }
  ecs::World world;
  platform::HeadlessContext context;
  render::SceneRenderer renderer;
};

enum class Shadows { cached, every_frame, off };

void frame(benchmark::State& state, Shadows shadows, bool textured = true) {
  DemoSite site(1, textured);
  site.renderer.render(site.world, width, height);  // uploads and the first shadow map
  site.context.gl().Finish();
  render::SceneRenderOptions options;
  options.shadows = shadows != Shadows::off;
  for (auto _ : state) {
    if (shadows == Shadows::every_frame) site.renderer.render_shadow_pass(site.world, width, height);
    site.renderer.render(site.world, width, height, options);
    site.renderer.render_hud_line("mode: present  gesture: none", width, height);
    site.context.gl().Finish();
  }
  state.SetLabel(std::string("1280x720, shadow map 2048") + (textured ? "" : ", no textures"));
}

void BM_SceneFrameShadowMapCached(benchmark::State& state) { frame(state, Shadows::cached); }
void BM_SceneFrameShadowMapEveryFrame(benchmark::State& state) { frame(state, Shadows::every_frame); }
void BM_SceneFrameNoShadows(benchmark::State& state) { frame(state, Shadows::off); }
void BM_SceneFrameUntextured(benchmark::State& state) { frame(state, Shadows::cached, false); }
BENCHMARK(BM_SceneFrameShadowMapCached)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_SceneFrameShadowMapEveryFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_SceneFrameNoShadows)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_SceneFrameUntextured)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// A frame as `render` and headless replays write it: drawn with N samples a pixel, resolved and
// read back as top-down RGBA8 (the read-back is the same at every N).
void BM_SceneFrameWritten(benchmark::State& state) {
  DemoSite site(static_cast<int>(state.range(0)));
  site.renderer.render(site.world, width, height);
  site.context.gl().Finish();
  for (auto _ : state) {
    site.renderer.render(site.world, width, height);
    site.renderer.render_hud_line("mode: present  gesture: none", width, height);
    benchmark::DoNotOptimize(site.context.read_pixels());
  }
  state.SetLabel("1280x720, shadow map 2048, MSAA " + std::to_string(site.context.samples()) + "x, read back");
}
BENCHMARK(BM_SceneFrameWritten)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// Each drawing style (0 shaded, 1 outlined, 2 sketch) at one sample a pixel, and the frame the
// issue sets a target for: outlined with materials and shadows at four samples a pixel.
void styled_frame(benchmark::State& state, DrawingStyle style, int samples) {
  DemoSite site(samples);
  render::SceneRenderOptions options;
  options.style = style;
  site.renderer.render(site.world, width, height, options);
  site.context.gl().Finish();
  for (auto _ : state) {
    site.renderer.render(site.world, width, height, options);
    site.renderer.render_hud_line("mode: present  gesture: none", width, height);
    site.context.gl().Finish();
  }
  state.SetLabel(std::string("1280x720, ") + style_name(style) + ", MSAA " + std::to_string(site.context.samples()) + "x");
}
void BM_SceneFrameStyle(benchmark::State& state) { styled_frame(state, static_cast<DrawingStyle>(state.range(0)), 1); }
void BM_SceneFrameOutlinedMsaa4(benchmark::State& state) { styled_frame(state, DrawingStyle::outlined, 4); }
BENCHMARK(BM_SceneFrameStyle)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_SceneFrameOutlinedMsaa4)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_ShadowPass(benchmark::State& state) {
  DemoSite site;
  site.renderer.render(site.world, width, height);
  for (auto _ : state) {
    site.renderer.render_shadow_pass(site.world, width, height);
    site.context.gl().Finish();
  }
  state.SetLabel("2048x2048 depth, demo site");
}
BENCHMARK(BM_ShadowPass)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace sks::bench
