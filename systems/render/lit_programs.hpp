#pragma once
// The lit pass's programs, one for each variant of the lit shader a frame draws with, each built
// the first time it is asked for: a material's textures, its alpha test, the selection's
// highlight and the sketch style are compiled in (systems/render/scene_shaders.hpp says why).

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/gfx/gl.hpp"
#include "engine/gfx/shader_program.hpp"

namespace sks::render {

struct LitVariant {
  bool alpha_test = false;        // MASK: fragments under the cutoff are discarded
  bool base_texture = false;
  bool emissive_texture = false;
  bool highlight = false;         // the selected building's tint and rim
  bool sketch = false;            // the sketch style's paper and hatching
  bool normal_texture = false;    // normals bent by a tangent-space normal map

  // 0 .. variant_count - 1, one per combination.
  std::uint32_t index() const;
  inline static constexpr std::uint32_t variant_count = 64;
};

struct LitUniforms {
  explicit LitUniforms(const gfx::ShaderProgram& program);
  GLint view_projection, shadow_map, light, shadow_texel, shadow_layer, shadow_bias, shadow_step, shadows, to_sun, sun, sky, ground, base_colour,
      base_texture, base_uv, emissive, emissive_texture, emissive_uv, normal_texture, normal_uv, normal_scale, alpha_cutoff, double_sided, blend, camera, highlight,
      highlight_colour, haze, haze_distance, linear, paper, ink;
};

struct LitProgram {
  LitProgram(const gl::Api& api, std::string program_name, const std::string& fragment_source);
  std::string name;  // before `program`, which keeps a pointer to it for its messages
  gfx::ShaderProgram program;
  LitUniforms uniforms;
  std::uint64_t frame = 0;  // the frame whose shared uniforms it holds (0: none yet)
};

class LitPrograms {
 public:
  explicit LitPrograms(const gl::Api& api) : api_(api) {}

  // Builds the variant on first use; throws std::runtime_error (the driver's log) if it does not build.
  LitProgram& get(const LitVariant& variant);
  std::size_t built_count() const;

 private:
  const gl::Api& api_;
  std::array<std::unique_ptr<LitProgram>, LitVariant::variant_count> programs_;
};

}  // namespace sks::render
