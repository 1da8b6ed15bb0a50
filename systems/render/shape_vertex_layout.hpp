#pragma once
// The vertex layout every shape quad (ShapeVertex: position, start, end, radii) is drawn with, at
// attribute locations 0 to 3 as stroke_shaders.hpp's shape_vertex reads them.

#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"

namespace sks::render {

// Records in `array` that its vertices come from `buffer` as tightly packed ShapeVertex values.
void bind_shape_vertex_layout(const gl::Api& api, const gfx::VertexArray& array, const gfx::Buffer& buffer);

}  // namespace sks::render
