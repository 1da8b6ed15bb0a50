#include "systems/render/shape_vertex_layout.hpp"

#include <cstddef>

#include "systems/render/stroke_geometry.hpp"

namespace sks::render {

namespace {

static_assert(sizeof(ShapeVertex) == 8 * sizeof(float), "ShapeVertex must be tightly packed floats");

void set_vertex_attribute(const gl::Api& api, GLuint location, std::size_t offset) {
  api.EnableVertexAttribArray(location);
  api.VertexAttribPointer(location, 2, GL_FLOAT, GL_FALSE, sizeof(ShapeVertex), reinterpret_cast<const void*>(offset));
}

}  // namespace

void bind_shape_vertex_layout(const gl::Api& api, const gfx::VertexArray& array, const gfx::Buffer& buffer) {
  api.BindVertexArray(array.id());
  api.BindBuffer(GL_ARRAY_BUFFER, buffer.id());
  set_vertex_attribute(api, 0, offsetof(ShapeVertex, position));
  set_vertex_attribute(api, 1, offsetof(ShapeVertex, start));
  set_vertex_attribute(api, 2, offsetof(ShapeVertex, end));
  set_vertex_attribute(api, 3, offsetof(ShapeVertex, radii));
  api.BindVertexArray(0);
  api.BindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace sks::render
