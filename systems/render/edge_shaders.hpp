#pragma once
// GLSL for the outlined and sketch styles' lines: each edge a quad widened in screen pixels from
// its two projected ends. A smooth edge shows only where the faces on its two sides turn one to
// the eye and one away (a silhouette); silhouettes are drawn wider, as SketchUp's profiles. The
// quad is pulled a little toward the eye so it wins the depth test against its own faces, and
// lines behind nearer faces stay hidden. The sketch style extends each line past its ends and
// wobbles it across, smoothly in world space so that joined segments stay joined. Edges between
// two faces turned away are dropped before they are rasterised: the mesh's near side hides them.

namespace sks::render::shaders {

inline constexpr const char* edge_vertex = R"glsl(#version 330 core
layout(location = 0) in vec3 a_this;
layout(location = 1) in vec3 a_other;
layout(location = 2) in vec3 a_normal_a;
layout(location = 3) in vec3 a_normal_b;
layout(location = 4) in vec2 a_side_smooth;
uniform mat4 u_model;             // the shape's place in the world (components/scene_mesh.hpp)
uniform mat4 u_view_projection;
uniform vec3 u_camera;
uniform int u_orthographic;
uniform vec3 u_forward;           // the camera's view direction
uniform vec2 u_viewport;          // pixels
uniform float u_width;            // pixels
uniform float u_silhouette_width;
uniform float u_extension;        // pixels past each end
uniform float u_wobble;           // pixels across
uniform float u_phase;

vec3 toward_eye(vec3 p) { return u_orthographic != 0 ? -u_forward : u_camera - p; }
vec3 pulled(vec3 p) { return p + (u_orthographic != 0 ? -u_forward * 0.3 : (u_camera - p) * 0.004); }

void main() {
  vec3 here = (u_model * vec4(a_this, 1.0)).xyz;
  vec3 there = (u_model * vec4(a_other, 1.0)).xyz;
  mat3 m = mat3(u_model);
  mat3 cofactors = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));  // normals' transform
  vec3 eye = toward_eye(0.5 * (here + there));
  float facing_a = dot(cofactors * a_normal_a, eye), facing_b = dot(cofactors * a_normal_b, eye);
  bool boundary = a_normal_a == a_normal_b;
  bool silhouette = facing_a * facing_b <= 0.0 && !boundary;
  // An edge between two faces turned away lies on the far side of its mesh, behind its near faces.
  bool behind = facing_a < 0.0 && facing_b < 0.0 && !boundary;
  vec4 p = u_view_projection * vec4(pulled(here), 1.0);
  vec4 q = u_view_projection * vec4(pulled(there), 1.0);
  if ((a_side_smooth.y > 0.5 && !silhouette) || behind || p.w < 1e-3 || q.w < 1e-3) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: nothing drawn
    return;
  }
  vec2 half_viewport = 0.5 * u_viewport;
  vec2 along = q.xy / q.w * half_viewport - p.xy / p.w * half_viewport;
  float length_px = length(along);
  vec2 dir = length_px > 1e-4 ? along / length_px : vec2(1.0, 0.0);
  vec2 across = vec2(-dir.y, dir.x);
  float width = silhouette ? u_silhouette_width : u_width;
  float wobble = sin(dot(here, vec3(0.71, 0.53, 0.97)) + u_phase) + 0.5 * sin(dot(here, vec3(1.93, -1.37, 1.21)) + 2.0 * u_phase);
  vec2 offset = across * (a_side_smooth.x * 0.5 * width + wobble * u_wobble) - dir * u_extension;
  p.xy += offset / half_viewport * p.w;
  gl_Position = p;
}
)glsl";

inline constexpr const char* edge_fragment = R"glsl(#version 330 core
uniform vec4 u_colour;            // as written: sRGB or linear, straight alpha
out vec4 frag_colour;
void main() { frag_colour = u_colour; }
)glsl";

}  // namespace sks::render::shaders
