#include "systems/render/lit_programs.hpp"

#include <set>

#include <gtest/gtest.h>

#include "engine/platform/headless_context.hpp"

namespace sks::render {
namespace {

LitVariant variant_of(std::uint32_t bits) {
  LitVariant v;
  v.alpha_test = (bits & 1u) != 0;
  v.base_texture = (bits & 2u) != 0;
  v.emissive_texture = (bits & 4u) != 0;
  v.highlight = (bits & 8u) != 0;
  v.sketch = (bits & 16u) != 0;
  v.normal_texture = (bits & 32u) != 0;
  return v;
}

TEST(LitPrograms, EveryVariantBuildsAndHasItsOwnProgram) {
  platform::HeadlessContext context({8, 8});
  LitPrograms programs(context.gl());
  std::set<GLuint> ids;
  for (std::uint32_t bits = 0; bits < LitVariant::variant_count; ++bits) {
    const LitVariant v = variant_of(bits);
    ASSERT_EQ(v.index(), bits);
    LitProgram& program = programs.get(v);
    ids.insert(program.program.id());
    EXPECT_NE(program.uniforms.view_projection, -1) << program.name;
    EXPECT_EQ(program.uniforms.base_texture != -1, v.base_texture) << program.name;
    // The sketch draws paper and graphite, no light of a surface's own.
    EXPECT_EQ(program.uniforms.emissive_texture != -1, v.emissive_texture && !v.sketch) << program.name;
    EXPECT_EQ(program.uniforms.alpha_cutoff != -1, v.alpha_test) << program.name;
    EXPECT_EQ(program.uniforms.highlight != -1, v.highlight) << program.name;
    EXPECT_EQ(program.uniforms.paper != -1, v.sketch) << program.name;
    EXPECT_EQ(program.uniforms.normal_texture != -1, v.normal_texture) << program.name;
  }
  EXPECT_EQ(ids.size(), LitVariant::variant_count);
  EXPECT_EQ(programs.built_count(), LitVariant::variant_count);
}

TEST(LitPrograms, AVariantIsBuiltOnceOnFirstUse) {
  platform::HeadlessContext context({8, 8});
  LitPrograms programs(context.gl());
  EXPECT_EQ(programs.built_count(), 0u);
  LitVariant textured;
  textured.base_texture = true;
  const LitProgram& first = programs.get(textured);
  EXPECT_EQ(&programs.get(textured), &first);
  EXPECT_EQ(programs.built_count(), 1u);
  EXPECT_EQ(first.name, "scene lit pass, textured");
}

}  // namespace
}  // namespace sks::render
