#include "systems/render/lit_programs.hpp"

#include <utility>

#include "systems/render/scene_shaders.hpp"

namespace sks::render {

namespace {

std::string fragment_source(const LitVariant& v) {
  std::string source = "#version 330 core\n";
  if (v.alpha_test) source += "#define ALPHA_TEST 1\n";
  if (v.base_texture) source += "#define BASE_TEXTURE 1\n";
  if (v.emissive_texture) source += "#define EMISSIVE_TEXTURE 1\n";
  if (v.highlight) source += "#define HIGHLIGHT 1\n";
  if (v.sketch) source += "#define SKETCH 1\n";
  if (v.normal_texture) source += "#define NORMAL_TEXTURE 1\n";
  return source + shaders::lit_fragment;
}

std::string program_name(const LitVariant& v) {
  std::string name = "scene lit pass";
  if (v.alpha_test) name += ", cut-out";
  if (v.base_texture) name += ", textured";
  if (v.emissive_texture) name += ", emission textured";
  if (v.highlight) name += ", highlighted";
  if (v.sketch) name += ", sketch";
  if (v.normal_texture) name += ", normal mapped";
  return name;
}

}  // namespace

std::uint32_t LitVariant::index() const {
  return (alpha_test ? 1u : 0u) | (base_texture ? 2u : 0u) | (emissive_texture ? 4u : 0u) | (highlight ? 8u : 0u) |
         (sketch ? 16u : 0u) | (normal_texture ? 32u : 0u);
}

// Uniforms that only some variants use are optional: -1 where a variant compiles them away.
LitUniforms::LitUniforms(const gfx::ShaderProgram& p)
    : view_projection(p.uniform("u_view_projection")),
      shadow_map(p.uniform("u_shadow_map")),
      light(p.uniform("u_light")),
      shadow_texel(p.uniform("u_shadow_texel")),
      shadow_layer(p.uniform("u_shadow_layer")),
      shadow_bias(p.uniform("u_shadow_bias")),
      shadow_step(p.uniform("u_shadow_step")),
      shadows(p.uniform("u_shadows")),
      to_sun(p.uniform("u_to_sun")),
      sun(p.optional_uniform("u_sun")),  // the sketch draws paper, not light
      sky(p.optional_uniform("u_sky")),
      ground(p.optional_uniform("u_ground")),
      base_colour(p.uniform("u_base_colour")),
      base_texture(p.optional_uniform("u_base_texture")),
      base_uv(p.optional_uniform("u_base_uv")),
      emissive(p.optional_uniform("u_emissive")),
      emissive_texture(p.optional_uniform("u_emissive_texture")),
      emissive_uv(p.optional_uniform("u_emissive_uv")),
      normal_texture(p.optional_uniform("u_normal_texture")),
      normal_uv(p.optional_uniform("u_normal_uv")),
      normal_scale(p.optional_uniform("u_normal_scale")),
      alpha_cutoff(p.optional_uniform("u_alpha_cutoff")),
      double_sided(p.uniform("u_double_sided")),
      blend(p.uniform("u_blend")),
      camera(p.uniform("u_camera")),
      highlight(p.optional_uniform("u_highlight")),
      highlight_colour(p.optional_uniform("u_highlight_colour")),
      haze(p.optional_uniform("u_haze")),
      haze_distance(p.uniform("u_haze_distance")),
      linear(p.uniform("u_linear")),
      paper(p.optional_uniform("u_paper")),
      ink(p.optional_uniform("u_ink")) {}

LitProgram::LitProgram(const gl::Api& api, std::string program_name, const std::string& fragment_source)
    : name(std::move(program_name)),
      program(api, name.c_str(), shaders::lit_vertex, fragment_source.c_str()),
      uniforms(program) {}

LitProgram& LitPrograms::get(const LitVariant& variant) {
  std::unique_ptr<LitProgram>& slot = programs_[variant.index()];
  if (slot == nullptr) slot = std::make_unique<LitProgram>(api_, program_name(variant), fragment_source(variant));
  return *slot;
}

std::size_t LitPrograms::built_count() const {
  std::size_t count = 0;
  for (const auto& program : programs_) count += program != nullptr ? 1 : 0;
  return count;
}

}  // namespace sks::render
