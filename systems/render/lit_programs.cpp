#include "systems/render/lit_programs.hpp"

#include <iterator>
#include <utility>

#include "systems/render/scene_shaders.hpp"

namespace sks::render {

namespace {

// Each feature a variant may have: its flag, the define that compiles it in, and its words in the
// program's name. Feature i is bit i of LitVariant::index().
struct Feature {
  bool LitVariant::*flag;
  const char* define;
  const char* name;
};
constexpr Feature features[] = {
    {&LitVariant::alpha_test, "ALPHA_TEST", "cut-out"},
    {&LitVariant::base_texture, "BASE_TEXTURE", "textured"},
    {&LitVariant::emissive_texture, "EMISSIVE_TEXTURE", "emission textured"},
    {&LitVariant::highlight, "HIGHLIGHT", "highlighted"},
    {&LitVariant::sketch, "SKETCH", "sketch"},
    {&LitVariant::normal_texture, "NORMAL_TEXTURE", "normal mapped"},
};
static_assert(std::size(features) <= 32 && (1u << std::size(features)) == LitVariant::variant_count);

std::string fragment_source(const LitVariant& v) {
  std::string source = "#version 330 core\n";
  for (const Feature& f : features)
    if (v.*f.flag) source += std::string("#define ") + f.define + " 1\n";
  return source + shaders::lit_fragment;
}

std::string program_name(const LitVariant& v) {
  std::string name = "scene lit pass";
  for (const Feature& f : features)
    if (v.*f.flag) name += std::string(", ") + f.name;
  return name;
}

}  // namespace

std::uint32_t LitVariant::index() const {
  std::uint32_t bits = 0;
  for (std::size_t i = 0; i < std::size(features); ++i)
    if (this->*features[i].flag) bits |= 1u << i;
  return bits;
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
