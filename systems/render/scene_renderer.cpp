#include "systems/render/scene_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "components/selected.hpp"
#include "components/sun.hpp"
#include "engine/gfx/canvas_fit.hpp"
#include "systems/render/render_style.hpp"
#include "systems/render/scene_camera.hpp"
#include "systems/render/edge_shaders.hpp"
#include "systems/render/scene_shaders.hpp"
#include "systems/render/uniform_setters.hpp"

namespace sks::render {

namespace {

using uniform::set;
using uniform::set_uv_transform;

float srgb_byte_value(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace

SceneRenderer::SceneRenderer(int shadow_map_size) : SceneRenderer(gl::current(), shadow_map_size) {}

SceneRenderer::EdgeUniforms::EdgeUniforms(const gfx::ShaderProgram& p)
    : model(p.uniform("u_model")),
      view_projection(p.uniform("u_view_projection")),
      camera(p.uniform("u_camera")),
      orthographic(p.uniform("u_orthographic")),
      forward(p.uniform("u_forward")),
      viewport(p.uniform("u_viewport")),
      width(p.uniform("u_width")),
      silhouette_width(p.uniform("u_silhouette_width")),
      extension(p.uniform("u_extension")),
      wobble(p.uniform("u_wobble")),
      phase(p.uniform("u_phase")),
      colour(p.uniform("u_colour")) {}

SceneRenderer::SceneRenderer(const gl::Api& api, int shadow_map_size)
    : api_(api),
      shadow_program_(api, "scene shadow pass", shaders::shadow_vertex, shaders::shadow_fragment),
      shadow_cutout_program_(api, "scene cut-out shadow pass", shaders::shadow_vertex, shaders::shadow_cutout_fragment),
      sky_program_(api, "scene sky pass", shaders::sky_vertex, shaders::sky_fragment),
      edge_program_(api, "scene edge lines", shaders::edge_vertex, shaders::edge_fragment),
      shadow_light_uniform_(shadow_program_.uniform("u_light")),
      shadow_cutout_(shadow_cutout_program_),
      lit_programs_(api),
      sky_{sky_program_.uniform("u_inverse_view_projection"), sky_program_.uniform("u_to_sun"),
           sky_program_.uniform("u_zenith"),          sky_program_.uniform("u_horizon"),
           sky_program_.uniform("u_sun_glow"),        sky_program_.uniform("u_sun"),
           sky_program_.uniform("u_sky"),             sky_program_.uniform("u_ground_colour"),
           sky_program_.uniform("u_ground_height"),   sky_program_.uniform("u_haze_distance"),
           sky_program_.uniform("u_linear"),        sky_program_.uniform("u_style"),
           sky_program_.uniform("u_paper")},
      edge_(edge_program_),
      textures_(api),
      sky_triangle_(api),
      shadow_map_(api, shadow_map_size, shadow_cascade_count),
      meshes_(api),
      instances_(api),
      edges_(api),
      hud_(api) {
  gl::check_error(api_, "SceneRenderer set-up");
}

void SceneRenderer::render(const ecs::World& world, int framebuffer_width, int framebuffer_height,
                           const SceneRenderOptions& options) {
  stats_ = {};
  if (framebuffer_width <= 0 || framebuffer_height <= 0) return;
  if (update_geometry(world)) forget_layers_that_saw_the_change();
  const gfx::CanvasFit area = options.canvas ? gfx::fit_canvas(framebuffer_width, framebuffer_height)
                                             : gfx::CanvasFit{0, 0, framebuffer_width, framebuffer_height};
  const float aspect = static_cast<float>(area.width) / static_cast<float>(area.height);
  const SceneCamera camera = options.camera ? scene_camera(*options.camera, aspect) : scene_camera(world, aspect, options.viewpoint);
  if (options.shadows) update_shadow_maps(world, camera);
  draw_lit(world, framebuffer_width, framebuffer_height, area, camera, options);
  gl::check_error(api_, "SceneRenderer::render");
}

void SceneRenderer::render_hud_line(std::string_view text, int framebuffer_width, int framebuffer_height, int row) {
  hud_.render(text, framebuffer_width, framebuffer_height, row);
}

bool SceneRenderer::update_geometry(const ecs::World& world) {
  const bool meshes_changed = meshes_.update(world);
  if (meshes_changed) {
    bounds_ = site_bounds(world);
    ground_ = far_ground(world, bounds_);
    ground_.colour *= glm::vec3(textures_.mean_colour(ground_.texture));
  }
  return meshes_changed;
}

void SceneRenderer::draw_lit(const ecs::World& world, int width, int height, const gfx::CanvasFit& area, const SceneCamera& camera,
                             const SceneRenderOptions& options) {
  const Sun* found_sun = world.read_singleton<Sun>();
  const Sun sun = found_sun != nullptr ? *found_sun : Sun{};
  const float sun_length = glm::length(sun.direction);
  const glm::vec3 to_sun = sun_length > 1e-6f ? -sun.direction / sun_length : glm::vec3(0.0f, 1.0f, 0.0f);
  const auto encoded = [&](float linear) { return options.linear ? linear : srgb_byte_value(linear); };

  api_.Viewport(0, 0, width, height);
  api_.Disable(GL_SCISSOR_TEST);
  api_.Disable(GL_BLEND);
  api_.DepthMask(GL_TRUE);
  if (options.canvas) {
    api_.ClearColor(style::letterbox.r, style::letterbox.g, style::letterbox.b, 1.0f);
    api_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    api_.Enable(GL_SCISSOR_TEST);
    api_.Scissor(area.x, height - area.y - area.height, area.width, area.height);
    api_.Viewport(area.x, height - area.y - area.height, area.width, area.height);
  }
  api_.ClearColor(encoded(style::sky.r), encoded(style::sky.g), encoded(style::sky.b), 1.0f);
  api_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  api_.Disable(GL_SCISSOR_TEST);
  const SkyLook look = sky_look(to_sun);
  FrameLight frame;
  frame.view_projection = camera.projection * camera.view;
  frame.camera = camera.position;
  frame.to_sun = to_sun;
  frame.sun = sun.color * (std::max(sun.intensity, 0.0f) / style::reference_sun_lux);
  frame.sky = glm::vec3(style::sky_light.r, style::sky_light.g, style::sky_light.b) * (0.15f + 0.85f * look.daylight);
  frame.haze = look.horizon;
  frame.shadows = options.shadows;
  frame.linear = options.linear;
  frame.style = shown_style(options.style, world.read_singleton<PresentationStyle>());
  stats_.style = frame.style;
  api_.Enable(GL_DEPTH_TEST);
  api_.DepthFunc(GL_LESS);
  api_.CullFace(GL_BACK);
  api_.ActiveTexture(GL_TEXTURE0);
  api_.BindTexture(GL_TEXTURE_2D_ARRAY, shadow_map_.texture());

  const SurfaceDraws draws = surface_draws(meshes_.meshes(), camera.position, &frame.view_projection);
  ++frame_serial_;
  current_lit_ = nullptr;
  draw_lit_parts(world, draws.opaque, frame, false);
  draw_lit_parts(world, draws.cutout, frame, false);
  api_.BindVertexArray(0);
  api_.Disable(GL_CULL_FACE);
  draw_sky(frame, look);
  if (frame.style != DrawingStyle::shaded) draw_edges(world, frame, camera, area.width, area.height);
  if (!draws.see_through.empty()) {
    // Over the sky too; the frame's alpha stays opaque.
    api_.Enable(GL_BLEND);
    api_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    api_.DepthMask(GL_FALSE);
    current_lit_ = nullptr;  // the sky's and the edges' programs came between
    draw_lit_parts(world, draws.see_through, frame, true);
    api_.DepthMask(GL_TRUE);
    api_.Disable(GL_BLEND);
    api_.Disable(GL_CULL_FACE);
    api_.BindVertexArray(0);
  }
  for (GLenum unit : {GL_TEXTURE3, GL_TEXTURE2, GL_TEXTURE1, GL_TEXTURE0}) {
    api_.ActiveTexture(unit);
    api_.BindTexture(GL_TEXTURE_2D, 0);
  }
  api_.BindTexture(GL_TEXTURE_2D_ARRAY, 0);
  api_.UseProgram(0);
  api_.Disable(GL_DEPTH_TEST);
}

const LitUniforms& SceneRenderer::use_lit_variant(const LitVariant& variant, const FrameLight& frame) {
  LitProgram& lit = lit_programs_.get(variant);
  const LitUniforms& u = lit.uniforms;
  if (current_lit_ != &lit) lit.program.use();
  current_lit_ = &lit;
  if (lit.frame == frame_serial_) return u;
  lit.frame = frame_serial_;
  api_.Uniform1i(u.shadow_map, 0);
  api_.Uniform1i(u.base_texture, 1);
  api_.Uniform1i(u.emissive_texture, 2);
  api_.Uniform1i(u.normal_texture, 3);
  api_.Uniform1i(u.shadows, frame.shadows ? 1 : 0);
  api_.Uniform1i(u.linear, frame.linear ? 1 : 0);
  set(api_, u.view_projection, frame.view_projection);
  std::array<glm::mat4, shadow_cascade_count> lights;
  std::array<float, shadow_cascade_count> texels{}, layers{}, biases{};
  for (std::size_t k = 0; k < lights.size(); ++k) {
    const LightFrustum& f = cascades_.frusta[k];
    lights[k] = f.view_projection;
    texels[k] = f.texel_size;
    layers[k] = static_cast<float>(cascades_.layer[k]);
    biases[k] = f.texel_size / std::max(f.depth_far - f.depth_near, 1e-3f);
  }
  api_.UniformMatrix4fv(u.light, shadow_cascade_count, GL_FALSE, glm::value_ptr(lights[0]));
  api_.Uniform1fv(u.shadow_texel, shadow_cascade_count, texels.data());
  api_.Uniform3f(u.shadow_layer, layers[0], layers[1], layers[2]);
  api_.Uniform3f(u.shadow_bias, biases[0], biases[1], biases[2]);
  const float step = 1.0f / static_cast<float>(shadow_map_.size());
  api_.Uniform2f(u.shadow_step, step, step);
  set(api_, u.to_sun, frame.to_sun);
  set(api_, u.sun, frame.sun);
  set(api_, u.sky, frame.sky);
  set(api_, u.haze, frame.haze);
  api_.Uniform1f(u.haze_distance, haze_distance(ground_));
  set(api_, u.ground, style::ground_light);
  set(api_, u.camera, frame.camera);
  set(api_, u.highlight_colour, style::selection);
  set(api_, u.paper, style::paper);
  set(api_, u.ink, style::graphite);
  return u;
}

void SceneRenderer::draw_lit_parts(const ecs::World& world, const std::vector<PartDraw>& draws, const FrameLight& frame,
                                   bool blend) {
  std::vector<float> highlights(draws.size());
  for (std::size_t i = 0; i < draws.size(); ++i) highlights[i] = highlight(world, draws[i].mesh->entity);
  instances_.upload(draws);
  for (const DrawRun& run : draw_runs(draws, highlights)) {
    const SurfaceMaterial& m = draws[run.first].part->material;
    const GLuint base = textures_.texture(m.base_color_texture);
    const GLuint emissive = textures_.texture(m.emissive_texture);
    const GLuint normals = textures_.texture(m.normal_texture);
    const float highlighted = highlights[run.first];
    LitVariant variant;
    variant.alpha_test = m.alpha == SurfaceAlpha::mask;
    variant.base_texture = base != 0;
    variant.sketch = frame.style == DrawingStyle::sketch;
    variant.emissive_texture = emissive != 0 && !variant.sketch;  // the sketch draws no light of its own
    variant.highlight = highlighted > 0.0f;
    variant.normal_texture = normals != 0;
    const LitUniforms& u = use_lit_variant(variant, frame);
    if (m.double_sided) api_.Disable(GL_CULL_FACE);
    else api_.Enable(GL_CULL_FACE);
    api_.Uniform4f(u.base_colour, m.base_color.x, m.base_color.y, m.base_color.z, m.base_color.w);
    api_.ActiveTexture(GL_TEXTURE1);
    api_.BindTexture(GL_TEXTURE_2D, base);
    set_uv_transform(api_, u.base_uv, m.base_color_texture);
    api_.ActiveTexture(GL_TEXTURE2);
    api_.BindTexture(GL_TEXTURE_2D, emissive);
    set_uv_transform(api_, u.emissive_uv, m.emissive_texture);
    api_.ActiveTexture(GL_TEXTURE3);
    api_.BindTexture(GL_TEXTURE_2D, normals);
    set_uv_transform(api_, u.normal_uv, m.normal_texture);
    api_.Uniform1f(u.normal_scale, m.normal_scale);
    set(api_, u.emissive, m.emissive);
    api_.Uniform1f(u.alpha_cutoff, m.alpha_cutoff);
    api_.Uniform1i(u.double_sided, m.double_sided ? 1 : 0);
    api_.Uniform1i(u.blend, blend ? 1 : 0);
    api_.Uniform1f(u.highlight, highlighted);
    instances_.draw(draws, run);
    stats_.draws += run.count;
    ++stats_.draw_calls;
  }
  api_.ActiveTexture(GL_TEXTURE0);
}

void SceneRenderer::draw_sky(const FrameLight& frame, const SkyLook& look) {
  // Only where nothing was drawn: the depth buffer still holds the clear value there.
  api_.Enable(GL_DEPTH_TEST);
  api_.DepthFunc(GL_LEQUAL);
  api_.DepthMask(GL_FALSE);
  sky_program_.use();
  set(api_, sky_.inverse_view_projection, glm::inverse(frame.view_projection));
  set(api_, sky_.to_sun, frame.to_sun);
  set(api_, sky_.zenith, look.zenith);
  set(api_, sky_.horizon, look.horizon);
  set(api_, sky_.sun_glow, look.sun_glow);
  set(api_, sky_.sun, frame.sun);
  set(api_, sky_.sky, frame.sky);
  set(api_, sky_.ground_colour, ground_.colour);
  api_.Uniform1f(sky_.ground_height, ground_.height);
  api_.Uniform1f(sky_.haze_distance, haze_distance(ground_));
  api_.Uniform1i(sky_.linear, frame.linear ? 1 : 0);
  api_.Uniform1i(sky_.style, static_cast<GLint>(frame.style));
  set(api_, sky_.paper, style::paper);
  api_.BindVertexArray(sky_triangle_.id());
  api_.DrawArrays(GL_TRIANGLES, 0, 3);
  api_.BindVertexArray(0);
  api_.DepthMask(GL_TRUE);
  api_.DepthFunc(GL_LESS);
}

void SceneRenderer::draw_edges(const ecs::World& world, const FrameLight& frame, const SceneCamera& camera, int viewport_width,
                               int viewport_height) {
  edges_.update(world, ground_.mesh);
  const bool sketch = frame.style == DrawingStyle::sketch;
  // Line widths are for a 720-pixel-high picture and grow with it.
  const float scale = std::max(1.0f, static_cast<float>(viewport_height) / 720.0f);
  const bool orthographic = camera.projection[3][3] == 1.0f;
  const glm::vec3 forward = -glm::vec3(camera.view[0][2], camera.view[1][2], camera.view[2][2]);
  const style::Rgba ink = sketch ? style::sketch_line : style::outline;
  const auto encoded = [&](float linear) { return frame.linear ? linear : srgb_byte_value(linear); };
  api_.Enable(GL_DEPTH_TEST);
  api_.DepthFunc(GL_LEQUAL);
  api_.DepthMask(GL_FALSE);
  api_.Disable(GL_CULL_FACE);
  api_.Enable(GL_BLEND);
  api_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  edge_program_.use();
  set(api_, edge_.view_projection, frame.view_projection);
  set(api_, edge_.camera, camera.position);
  api_.Uniform1i(edge_.orthographic, orthographic ? 1 : 0);
  set(api_, edge_.forward, forward);
  api_.Uniform2f(edge_.viewport, static_cast<float>(viewport_width), static_cast<float>(viewport_height));
  api_.Uniform4f(edge_.colour, encoded(ink.r), encoded(ink.g), encoded(ink.b), ink.a);
  // The sketch draws every line twice, each stroke wobbling its own way and running past the ends.
  const int strokes = sketch ? 2 : 1;
  for (int stroke = 0; stroke < strokes; ++stroke) {
    api_.Uniform1f(edge_.width, (sketch ? 1.1f : 1.25f) * scale);
    api_.Uniform1f(edge_.silhouette_width, (sketch ? 1.6f : 2.5f) * scale);
    api_.Uniform1f(edge_.extension, sketch ? (stroke == 0 ? 6.0f : 3.0f) * scale : 0.0f);
    api_.Uniform1f(edge_.wobble, sketch ? 1.3f * scale : 0.0f);
    api_.Uniform1f(edge_.phase, stroke == 0 ? 0.0f : 2.1f);
    for (const EdgeLineBuffers::Drawn& drawn : edges_.lines()) {
      if (drawn.lines->index_count == 0) continue;
      set(api_, edge_.model, drawn.model);
      api_.BindVertexArray(drawn.lines->array.id());
      api_.DrawElements(GL_TRIANGLES, drawn.lines->index_count, GL_UNSIGNED_INT, nullptr);
      if (stroke == 0) ++stats_.line_draws;
    }
  }
  api_.BindVertexArray(0);
  api_.Disable(GL_BLEND);
  api_.DepthMask(GL_TRUE);
  api_.DepthFunc(GL_LESS);
}

float SceneRenderer::highlight(const ecs::World& world, ecs::Entity entity) const {
  const Selected* selected = world.find_read<Selected>(entity);
  if (selected == nullptr) return 0.0f;
  if (world.tick() < selected->since_tick) return 1.0f;
  const float since = static_cast<float>(world.tick() - selected->since_tick);
  return std::min(1.0f, since / static_cast<float>(style::selection_fade_ticks));
}

}  // namespace sks::render
