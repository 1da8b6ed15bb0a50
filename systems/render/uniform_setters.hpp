#pragma once
// Setting a GL uniform from the renderer's values (colours, vectors, matrices, a texture's
// KHR_texture_transform): what the scene renderer's lit and shadow passes share.

#include <cmath>

#include <glm/matrix.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "components/mesh_shape.hpp"
#include "engine/gfx/gl.hpp"
#include "systems/render/render_style.hpp"

namespace sks::render::uniform {

inline void set(const gl::Api& api, GLint location, style::Rgb c) { api.Uniform3f(location, c.r, c.g, c.b); }
inline void set(const gl::Api& api, GLint location, glm::vec3 v) { api.Uniform3f(location, v.x, v.y, v.z); }
inline void set(const gl::Api& api, GLint location, const glm::mat4& m) {
  api.UniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(m));
}

// KHR_texture_transform's matrix, translation * rotation * scale, column by column as the
// ratified extension writes it in GLSL.
inline void set_uv_transform(const gl::Api& api, GLint location, const SurfaceTexture& t) {
  const float c = std::cos(t.rotation), s = std::sin(t.rotation);
  const glm::mat3 translation(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, t.offset.x, t.offset.y, 1.0f);
  const glm::mat3 rotation(c, s, 0.0f, -s, c, 0.0f, 0.0f, 0.0f, 1.0f);
  const glm::mat3 scale(t.scale.x, 0.0f, 0.0f, 0.0f, t.scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
  api.UniformMatrix3fv(location, 1, GL_FALSE, glm::value_ptr(translation * rotation * scale));
}

}  // namespace sks::render::uniform
