#pragma once
// Draws the presentation site: shadow passes from the sun into three cascades (two fitted to the
// nearest parts of the view, one to the whole site: systems/render/shadow_cascades.hpp), then the
// lit pass (each part in its material: base colour and texture, emission, cut-out and see-through
// alpha, one or both sides; sun with PCF shadows on everything, ground included; a sky term; the
// selected building tinted with a rim), gamma-correct, into the current framebuffer. Reads the
// World, never writes it; the same World, size and camera give the same pixels every time. Meshes
// are uploaded once and again only when their DeformedMesh changes, textures once per image; a
// cascade is rendered again only when its frustum moved or a mesh changed within its window.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "components/presentation_camera.hpp"
#include "components/presentation_style.hpp"
#include "engine/ecs/world.hpp"
#include "engine/gfx/canvas_fit.hpp"
#include "engine/gfx/gl.hpp"
#include "engine/gfx/shader_program.hpp"
#include "engine/gfx/gl_objects.hpp"
#include "systems/render/atmosphere.hpp"
#include "systems/render/edge_line_buffers.hpp"
#include "systems/render/hud_line.hpp"
#include "systems/render/light_frustum.hpp"
#include "systems/render/lit_programs.hpp"
#include "systems/render/scene_camera.hpp"
#include "systems/render/scene_mesh_buffers.hpp"
#include "systems/render/shadow_cascades.hpp"
#include "systems/render/shadow_map.hpp"
#include "systems/render/instanced_draws.hpp"
#include "systems/render/surface_draws.hpp"
#include "systems/render/texture_library.hpp"

namespace sks::render {

struct SceneRenderOptions {
  bool shadows = true;
  std::optional<std::uint32_t> viewpoint;  // draw from this Viewpoint (its `order`), not the camera
  std::optional<PresentationCamera> camera;  // draw from this pose, not the World's (frames between ticks)
  // Into the 1280x720 canvas fitted into the framebuffer with bars beside it, as the pointer is
  // mapped (the live presentation); otherwise the whole framebuffer at its own aspect.
  bool canvas = false;
  bool linear = false;  // linear light out, for float targets (EXR), instead of sRGB
  // The style a session starts in; the World's PresentationStyle (V presses) moves it on.
  DrawingStyle style = DrawingStyle::shaded;
};

struct SceneFrameStats {
  int shadow_layers = 0;     // shadow cascades rendered for this frame
  bool shadow_pass() const { return shadow_layers > 0; }
  std::size_t draws = 0;     // surface parts drawn in the lit pass (one per material of each mesh)
  std::size_t draw_calls = 0;  // the lit pass's GL draws: the copies of a shape's part drawn at once make one
  DrawingStyle style = DrawingStyle::shaded;  // as drawn
  std::size_t line_draws = 0;  // meshes whose edges were drawn (outlined and sketch styles)
};

class SceneRenderer {
 public:
  inline static constexpr int default_shadow_map_size = 2048;

  // Uses the GL table of the current context (gl::current()), which must be current for every
  // later call and for the destructor. Throws if there is none or a shader does not build.
  explicit SceneRenderer(int shadow_map_size = default_shadow_map_size);
  SceneRenderer(const gl::Api& api, int shadow_map_size = default_shadow_map_size);
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // One frame into the current framebuffer, width x height pixels. Throws std::runtime_error
  // when options.viewpoint names no viewpoint.
  void render(const ecs::World& world, int framebuffer_width, int framebuffer_height,
              const SceneRenderOptions& options = {});
  // `text` over the top-left corner of what render() drew.
  void render_hud_line(std::string_view text, int framebuffer_width, int framebuffer_height, int row = 0);

  // Renders every shadow cascade now, cached or not, for the World's camera at that size
  // (benchmarks measure it alone).
  void render_shadow_pass(const ecs::World& world, int framebuffer_width, int framebuffer_height);

  const SceneFrameStats& last_frame() const { return stats_; }
  std::size_t upload_count() const { return meshes_.upload_count(); }
  std::size_t texture_decode_count() const { return textures_.decode_count(); }
  // Images that could not be decoded since the last call, each once ("file /images/2 (x.png): why").
  std::vector<std::string> take_warnings() { return textures_.take_warnings(); }

 private:
  struct ShadowUniforms {
    explicit ShadowUniforms(const gfx::ShaderProgram& program);
    GLint light, base_texture, base_uv, textured, base_alpha, alpha_cutoff;
  };
  // What every lit part of one frame shares.
  struct FrameLight {
    glm::mat4 view_projection;
    glm::vec3 camera, to_sun, sun, sky, haze;
    bool shadows, linear;
    DrawingStyle style;
  };
  struct SkyUniforms {
    GLint inverse_view_projection, to_sun, zenith, horizon, sun_glow, sun, sky, ground_colour, ground_height, haze_distance,
        linear, style, paper;
  };
  struct EdgeUniforms {
    explicit EdgeUniforms(const gfx::ShaderProgram& program);
    GLint model, view_projection, camera, orthographic, forward, viewport, width, silhouette_width, extension, wobble, phase, colour;
  };

  // Uploads what changed; true when the shadow maps must be rendered again.
  bool update_geometry(const ecs::World& world);
  // After a mesh changed: the layers whose window saw it are to be drawn again.
  void forget_layers_that_saw_the_change();
  // Fits the cascades to the camera and renders those whose frustum moved.
  void update_shadow_maps(const ecs::World& world, const SceneCamera& camera);
  void draw_shadow_layer(int layer, const LightFrustum& frustum, const SurfaceDraws& draws);
  void draw_shadow_parts(const std::vector<PartDraw>& draws, const LightFrustum& frustum, const ShadowUniforms* cutout);
  void draw_lit(const ecs::World& world, int width, int height, const gfx::CanvasFit& area, const SceneCamera& camera,
                const SceneRenderOptions& options);
  // Makes the variant current, its frame-wide uniforms set once a frame.
  const LitUniforms& use_lit_variant(const LitVariant& variant, const FrameLight& frame);
  void draw_lit_parts(const ecs::World& world, const std::vector<PartDraw>& draws, const FrameLight& frame, bool blend);
  void draw_sky(const FrameLight& frame, const SkyLook& look);
  void draw_edges(const ecs::World& world, const FrameLight& frame, const SceneCamera& camera, int viewport_width, int viewport_height);
  float highlight(const ecs::World& world, ecs::Entity entity) const;

  const gl::Api& api_;
  gfx::ShaderProgram shadow_program_;
  gfx::ShaderProgram shadow_cutout_program_;
  gfx::ShaderProgram sky_program_;
  gfx::ShaderProgram edge_program_;
  GLint shadow_light_uniform_;
  ShadowUniforms shadow_cutout_;
  LitPrograms lit_programs_;
  const LitProgram* current_lit_ = nullptr;
  std::uint64_t frame_serial_ = 0;
  SkyUniforms sky_;
  EdgeUniforms edge_;
  TextureLibrary textures_;
  gfx::VertexArray sky_triangle_;  // empty: the sky's vertices come from gl_VertexID
  ShadowMap shadow_map_;
  SceneMeshBuffers meshes_;
  InstanceStream instances_;
  EdgeLineBuffers edges_;
  HudLine hud_;
  SiteBounds bounds_;
  FarGround ground_;
  ShadowCascades cascades_;
  // What each layer of the map holds (none: to be drawn).
  std::array<std::optional<LightFrustum>, shadow_cascade_count> drawn_layers_;
  SceneFrameStats stats_;
};

}  // namespace sks::render
