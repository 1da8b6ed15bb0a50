#pragma once
// GLSL for the stroke renderer. Each quad carries one whole shape in flat attributes and the
// fragment shader measures its distance to that shape, so edges are anti-aliased over one
// framebuffer pixel at any zoom, and round caps and joins need no extra geometry.

namespace sks::render::shaders {

// Canvas pixels (origin top-left, y down) -> clip space of the canvas viewport.
inline constexpr const char* shape_vertex = R"glsl(#version 330 core
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_start;
layout(location = 2) in vec2 a_end;
layout(location = 3) in vec2 a_radii;

uniform vec2 u_canvas_size;

out vec2 v_canvas;
flat out vec2 v_start;
flat out vec2 v_end;
flat out vec2 v_radii;

void main() {
  v_canvas = a_position;
  v_start = a_start;
  v_end = a_end;
  v_radii = a_radii;
  vec2 unit = a_position / u_canvas_size;
  gl_Position = vec4(unit.x * 2.0 - 1.0, 1.0 - unit.y * 2.0, 0.0, 1.0);
}
)glsl";

// A tapered capsule: the distance to the segment minus the radius interpolated along it.
// The output is paper blended towards ink by coverage; drawn with GL_MIN blending (see
// stroke_renderer.cpp) so overlapping quads of the same line never darken their joins.
inline constexpr const char* capsule_fragment = R"glsl(#version 330 core
in vec2 v_canvas;
flat in vec2 v_start;
flat in vec2 v_end;
flat in vec2 v_radii;

uniform float u_feather;
uniform vec3 u_paper;
uniform vec3 u_ink;

out vec4 frag_colour;

float capsule_distance(vec2 p, vec2 a, vec2 b, float radius_a, float radius_b) {
  vec2 ab = b - a;
  float length_squared = dot(ab, ab);
  float t = length_squared > 0.0 ? clamp(dot(p - a, ab) / length_squared, 0.0, 1.0) : 0.0;
  return length(p - (a + t * ab)) - mix(radius_a, radius_b, t);
}

void main() {
  float d = capsule_distance(v_canvas, v_start, v_end, v_radii.x, v_radii.y);
  float coverage = 1.0 - smoothstep(-0.5 * u_feather, 0.5 * u_feather, d);
  if (coverage <= 0.0) discard;
  frag_colour = vec4(mix(u_paper, u_ink, coverage), 1.0);
}
)glsl";

// A ring around v_start: radius v_radii.x, half thickness v_radii.y; alpha-blended.
inline constexpr const char* ring_fragment = R"glsl(#version 330 core
in vec2 v_canvas;
flat in vec2 v_start;
flat in vec2 v_end;
flat in vec2 v_radii;

uniform float u_feather;
uniform vec4 u_colour;

out vec4 frag_colour;

void main() {
  float d = abs(length(v_canvas - v_start) - v_radii.x) - v_radii.y;
  float coverage = 1.0 - smoothstep(-0.5 * u_feather, 0.5 * u_feather, d);
  if (coverage <= 0.0) discard;
  frag_colour = vec4(u_colour.rgb, u_colour.a * coverage);
}
)glsl";

}  // namespace sks::render::shaders
