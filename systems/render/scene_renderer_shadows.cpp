// The scene renderer's shadow pass: the cascades fitted to the camera, and each layer drawn
// again only when the site or the cascade changed (SceneRenderer, scene_renderer.hpp).
#include "systems/render/scene_renderer.hpp"

#include <algorithm>

#include "components/sun.hpp"
#include "systems/render/scene_camera.hpp"
#include "systems/render/uniform_setters.hpp"

namespace sks::render {

namespace {

using uniform::set;
using uniform::set_uv_transform;

// Slope-scaled depth bias of the shadow pass: GL units of depth slope and of depth resolution.
constexpr float shadow_slope_bias = 1.5f;
constexpr float shadow_constant_bias = 2.0f;

}  // namespace

SceneRenderer::ShadowUniforms::ShadowUniforms(const gfx::ShaderProgram& p)
    : light(p.uniform("u_light")),
      base_texture(p.uniform("u_base_texture")),
      base_uv(p.uniform("u_base_uv")),
      textured(p.uniform("u_textured")),
      base_alpha(p.uniform("u_base_alpha")),
      alpha_cutoff(p.uniform("u_alpha_cutoff")) {}

void SceneRenderer::render_shadow_pass(const ecs::World& world, int framebuffer_width, int framebuffer_height) {
  update_geometry(world);
  drawn_layers_.fill(std::nullopt);
  const float aspect = static_cast<float>(std::max(framebuffer_width, 1)) / static_cast<float>(std::max(framebuffer_height, 1));
  update_shadow_maps(world, scene_camera(world, aspect));
  gl::check_error(api_, "SceneRenderer::render_shadow_pass");
}

void SceneRenderer::forget_layers_that_saw_the_change() {
  const SceneMeshBuffers::Box& box = meshes_.changed_box();
  for (std::optional<LightFrustum>& layer : drawn_layers_)
    if (layer && (box.empty || may_be_seen(0.5f * (box.lo + box.hi), 0.5f * (box.hi - box.lo), layer->view_projection, false)))
      layer.reset();
}

void SceneRenderer::update_shadow_maps(const ecs::World& world, const SceneCamera& camera) {
  const Sun* sun = world.read_singleton<Sun>();
  cascades_ = cached_cascades(fit_shadow_cascades(sun != nullptr ? sun->direction : Sun{}.direction, bounds_, camera.view,
                                                  camera.projection, shadow_map_.size()),
                              drawn_layers_);
  std::optional<SurfaceDraws> draws;  // made when a layer is drawn
  for (int k = 0; k < shadow_cascade_count; ++k) {
    const auto ki = static_cast<std::size_t>(k);
    if (cascades_.layer[ki] != k) continue;  // this cascade reads the site's layer
    if (drawn_layers_[ki] && *drawn_layers_[ki] == cascades_.frusta[ki]) continue;
    if (!draws) draws = surface_draws(meshes_.meshes(), camera.position);
    draw_shadow_layer(k, cascades_.frusta[ki], *draws);
    drawn_layers_[ki] = cascades_.frusta[ki];
    ++stats_.shadow_layers;
  }
}

void SceneRenderer::draw_shadow_layer(int layer, const LightFrustum& frustum, const SurfaceDraws& draws) {
  shadow_map_.begin(layer);
  api_.Enable(GL_DEPTH_TEST);
  api_.DepthFunc(GL_LESS);
  // Closed buildings and trees cast from their back faces, so their lit faces never meet their
  // own depth; single-sided flat scenery (ground, courts, water) faces the sun and casts nothing.
  api_.CullFace(GL_FRONT);
  api_.Enable(GL_POLYGON_OFFSET_FILL);
  api_.PolygonOffset(shadow_slope_bias, shadow_constant_bias);
  shadow_program_.use();
  set(api_, shadow_light_uniform_, frustum.view_projection);
  draw_shadow_parts(draws.opaque, frustum, nullptr);
  shadow_cutout_program_.use();
  set(api_, shadow_cutout_.light, frustum.view_projection);
  api_.Uniform1i(shadow_cutout_.base_texture, 1);
  draw_shadow_parts(draws.cutout, frustum, &shadow_cutout_);
  draw_shadow_parts(draws.see_through, frustum, &shadow_cutout_);
  api_.Disable(GL_POLYGON_OFFSET_FILL);
  api_.Enable(GL_CULL_FACE);
  api_.CullFace(GL_BACK);
  api_.BindVertexArray(0);
  api_.ActiveTexture(GL_TEXTURE1);
  api_.BindTexture(GL_TEXTURE_2D, 0);
  api_.ActiveTexture(GL_TEXTURE0);
  shadow_map_.end();
}

void SceneRenderer::draw_shadow_parts(const std::vector<PartDraw>& draws, const LightFrustum& frustum,
                                      const ShadowUniforms* cutout) {
  std::vector<PartDraw> seen;
  for (const PartDraw& draw : draws)
    if (may_be_seen(draw.mesh->centre, draw.mesh->half_size, frustum.view_projection, false)) seen.push_back(draw);
  instances_.upload(seen);
  for (const DrawRun& run : draw_runs(seen)) {
    const SurfaceMaterial& m = seen[run.first].part->material;
    // Cut-outs and glass are thin sheets (leaf cards, panes) with no back to cast from.
    if (m.double_sided || cutout != nullptr) api_.Disable(GL_CULL_FACE);
    else api_.Enable(GL_CULL_FACE);
    if (cutout != nullptr) {
      const GLuint texture = textures_.texture(m.base_color_texture);
      api_.ActiveTexture(GL_TEXTURE1);
      api_.BindTexture(GL_TEXTURE_2D, texture);
      api_.Uniform1i(cutout->textured, texture != 0 ? 1 : 0);
      set_uv_transform(api_, cutout->base_uv, m.base_color_texture);
      api_.Uniform1f(cutout->base_alpha, m.base_color.w);
      // A see-through surface casts where it is more solid than not.
      api_.Uniform1f(cutout->alpha_cutoff, m.alpha == SurfaceAlpha::mask ? m.alpha_cutoff : 0.5f);
    }
    instances_.draw(seen, run);
  }
}

}  // namespace sks::render
