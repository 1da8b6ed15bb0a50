#pragma once
// GLSL for the presentation scene: a depth-only pass from the sun into the shadow map (with an
// alpha-tested variant for cut-out and see-through materials), the sky and the endless ground
// under it (systems/render/atmosphere.hpp), and the lit pass (the material's base colour and
// texture, Lambert sun with 4-tap PCF shadows over a 3x3 footprint, a hemisphere sky term,
// emission, haze by distance, the selection's tint and rim) that writes sRGB, since the default
// framebuffers we draw into are not sRGB-capable. The lit pass is built in variants
// (systems/render/lit_programs.hpp) by the defines ALPHA_TEST, BASE_TEXTURE, EMISSIVE_TEXTURE,
// HIGHLIGHT, SKETCH and NORMAL_TEXTURE rather than branching on uniforms: llvmpipe runs both sides of every
// branch, texture fetches included, and a shader that may discard loses the early depth test.

namespace sks::render::shaders {

inline constexpr const char* shadow_vertex = R"glsl(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in mat4 a_model;  // per instance: the shape's place in the world
uniform mat4 u_light;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = u_light * (a_model * vec4(a_position, 1.0));
}
)glsl";

inline constexpr const char* shadow_fragment = R"glsl(#version 330 core
void main() {}
)glsl";

// Cut-out leaves and see-through glass cast where they are at least `u_alpha_cutoff` opaque.
inline constexpr const char* shadow_cutout_fragment = R"glsl(#version 330 core
in vec2 v_uv;
uniform sampler2D u_base_texture;
uniform mat3 u_base_uv;           // KHR_texture_transform
uniform int u_textured;
uniform float u_base_alpha;
uniform float u_alpha_cutoff;
void main() {
  float alpha = u_base_alpha * (u_textured != 0 ? texture(u_base_texture, (u_base_uv * vec3(v_uv, 1.0)).xy).a : 1.0);
  if (alpha < u_alpha_cutoff) discard;
}
)glsl";

// One triangle over the whole viewport at the far plane, drawn after the site where the depth
// buffer is still clear, so covered pixels cost nothing. Each pixel's view ray comes from the
// inverse view-projection at the near and middle depths, whose homogeneous points are linear
// across the screen: perspective and orthographic cameras alike see the sky above, ground below.
inline constexpr const char* sky_vertex = R"glsl(#version 330 core
uniform mat4 u_inverse_view_projection;
out vec4 v_near;
out vec4 v_middle;
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  v_near = u_inverse_view_projection * vec4(p, -1.0, 1.0);
  v_middle = u_inverse_view_projection * vec4(p, 0.0, 1.0);
  gl_Position = vec4(p, 1.0, 1.0);
}
)glsl";

// Below the horizon the ray meets the ground plane, lit as flat ground is (without shadows: the
// site's casters stand on the site's own ground) and hazed by its distance as the lit pass hazes.
inline constexpr const char* sky_fragment = R"glsl(#version 330 core
in vec4 v_near;
in vec4 v_middle;
uniform vec3 u_to_sun;
uniform vec3 u_zenith;
uniform vec3 u_horizon;
uniform vec3 u_sun_glow;
uniform vec3 u_sun;               // irradiance, linear
uniform vec3 u_sky;
uniform vec3 u_ground_colour;
uniform float u_ground_height;
uniform float u_haze_distance;
uniform int u_linear;
uniform int u_style;              // 2: sketch, on paper
uniform vec3 u_paper;
out vec4 frag_colour;

vec3 srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 s1 = sqrt(c), s2 = sqrt(s1), s3 = sqrt(s2);
  return mix(12.92 * c, 0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3, step(vec3(0.0031308), c));
}

// A value in 0..1 per pixel, for the paper's grain.
float grain(vec2 pixel) { return fract(sin(dot(pixel, vec2(12.9898, 78.233))) * 43758.5453); }

void main() {
  if (u_style == 2) {
    vec3 paper = u_paper * (0.985 + 0.015 * grain(floor(gl_FragCoord.xy)));
    frag_colour = vec4(u_linear != 0 ? paper : srgb(paper), 1.0);
    return;
  }
  vec3 origin = v_near.xyz / v_near.w;
  vec3 ray = normalize(v_middle.xyz / v_middle.w - origin);
  vec3 colour;
  if (ray.y < 0.0 && origin.y > u_ground_height) {
    float distance = (u_ground_height - origin.y) / ray.y;
    vec3 ground = u_ground_colour * (u_sky + u_sun * max(u_to_sun.y, 0.0));
    colour = mix(ground, u_horizon, 1.0 - exp(-distance / u_haze_distance));
  } else {
    colour = mix(u_horizon, u_zenith, sqrt(max(ray.y, 0.0)));
    float toward = max(dot(ray, u_to_sun), 0.0);
    float t4 = toward * toward * toward * toward;
    colour += u_sun_glow * (t4 * t4 * t4);
    colour += vec3(6.0) * smoothstep(0.99996, 0.99999, toward) * step(0.0, u_to_sun.y);  // the disc, half a degree
  }
  frag_colour = vec4(u_linear != 0 ? colour : srgb(colour), 1.0);
}
)glsl";

inline constexpr const char* lit_vertex = R"glsl(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in mat4 a_model;  // per instance: the shape's place in the world
uniform mat4 u_view_projection;
uniform mat4 u_light[3];          // each shadow cascade's, nearest first
uniform float u_shadow_texel[3];  // metres per texel in each
uniform vec3 u_to_sun;
uniform int u_double_sided;
out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_shadow0;               // the receiver in each cascade: x, y, depth in 0..1
out vec3 v_shadow1;
out vec3 v_shadow2;
void main() {
  // Normals go by the cofactors of the model's linear part (its determinant times the inverse
  // transpose): at right angles to their surface under any scale, and facing out under a
  // mirroring one, whose shape had its winding flipped (components/scene_mesh.hpp).
  mat3 m = mat3(a_model);
  vec3 world = (a_model * vec4(a_position, 1.0)).xyz;
  vec3 normal = normalize(mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1])) * a_normal);
  v_world = world;
  v_normal = normal;
  v_uv = a_uv;
  // The sun's projection is orthographic, so the shadow coordinates interpolate exactly; a
  // two-sided surface is offset toward the side the sun lights.
  vec3 n = normal;
  if (u_double_sided != 0 && dot(n, u_to_sun) < 0.0) n = -n;
  vec3 offset = n * (1.5 * (1.0 - max(dot(n, u_to_sun), 0.0)) + 0.5);
  v_shadow0 = (u_light[0] * vec4(world + offset * u_shadow_texel[0], 1.0)).xyz * 0.5 + 0.5;
  v_shadow1 = (u_light[1] * vec4(world + offset * u_shadow_texel[1], 1.0)).xyz * 0.5 + 0.5;
  v_shadow2 = (u_light[2] * vec4(world + offset * u_shadow_texel[2], 1.0)).xyz * 0.5 + 0.5;
  gl_Position = u_view_projection * vec4(world, 1.0);
}
)glsl";

// Shadow lookups move the receiver along its normal by about a texel, more where the sun grazes
// it (normal-offset shadows, worked out per vertex), and compare a texel closer to the light: together with the shadow
// pass's slope-scaled polygon offset this keeps lit faces free of acne without detaching shadows.
// Each sampler2DArrayShadow tap is a hardware 2x2 comparison, so four taps half a texel apart weigh a
// 3x3 footprint 1-2-1 in each axis: edges soften over about 1.5 texels at under half the taps.
// Textures are stored as plain RGBA8 and their sRGB decoded here, after filtering (a cubic
// within 0.3 % of the curve): llvmpipe's sRGB sampling cost more than a sixth of a frame.
inline constexpr const char* lit_fragment = R"glsl(
in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_shadow0;
in vec3 v_shadow1;
in vec3 v_shadow2;

uniform sampler2DArrayShadow u_shadow_map;
uniform vec3 u_shadow_layer;      // the map layer each cascade reads
uniform vec3 u_shadow_bias;       // a texel of each, in its depth units
uniform vec2 u_shadow_step;       // 1 / map size
uniform int u_shadows;
uniform vec3 u_to_sun;
uniform vec3 u_sun;               // irradiance, linear
uniform vec3 u_sky;
uniform vec3 u_ground;
uniform vec4 u_base_colour;       // linear RGBA
uniform sampler2D u_base_texture; // sRGB-encoded RGBA8
uniform mat3 u_base_uv;           // each texture's coordinates moved as KHR_texture_transform says
uniform vec3 u_emissive;
uniform sampler2D u_emissive_texture;
uniform mat3 u_emissive_uv;
uniform sampler2D u_normal_texture; // tangent space, linear
uniform mat3 u_normal_uv;
uniform float u_normal_scale;
uniform float u_alpha_cutoff;
uniform int u_double_sided;       // back faces are lit as seen, their normal turned toward the eye
uniform int u_blend;              // see-through (BLEND): alpha out for blending; otherwise opaque
uniform vec3 u_camera;
uniform float u_highlight;        // 0..1
uniform vec3 u_highlight_colour;
uniform vec3 u_haze;              // the horizon's colour
uniform float u_haze_distance;
uniform int u_linear;             // 1: linear light out (float targets), 0: sRGB
uniform vec3 u_paper;
uniform vec3 u_ink;

out vec4 frag_colour;

#ifdef SKETCH
// The sketch style: paper washed with a hint of the material, lighter where the sun falls, and
// diagonal hatching, denser toward full shade.
vec3 sketch_tone(vec3 base, float light, float distance) {
  vec3 wash = mix(u_paper, u_paper * clamp(base * 1.8, 0.0, 1.0), 0.22);
  vec3 colour = wash * (0.86 + 0.14 * light);
  float shade = 1.0 - light;
  float diagonal = fract((gl_FragCoord.x - gl_FragCoord.y) / 6.0);
  float cross_hatch = fract((gl_FragCoord.x + gl_FragCoord.y) / 6.0);
  float hatch = step(diagonal, 0.22) * smoothstep(0.3, 0.7, shade) + step(cross_hatch, 0.18) * smoothstep(0.75, 1.0, shade);
  colour = mix(colour, u_ink, min(hatch, 1.0) * 0.42);
  return mix(colour, u_paper, 1.0 - exp(-distance / (0.6 * u_haze_distance)));
}
#endif

// Inside a cascade with room for the PCF footprint.
bool covers(vec3 c) {
  vec2 margin = 2.0 * u_shadow_step;
  return all(greaterThan(c.xy, margin)) && all(lessThan(c.xy, 1.0 - margin)) && c.z <= 1.0;
}

// The nearest cascade that covers the point; the last (the whole site) covers all that casts.
float lit_fraction() {
  // Selects, not indexing: llvmpipe gathers for an index that varies across pixels.
  bool in0 = covers(v_shadow0), in1 = covers(v_shadow1);
  vec3 c = in0 ? v_shadow0 : (in1 ? v_shadow1 : v_shadow2);
  if (u_shadows == 0 || c.z > 1.0) return 1.0;
  float layer = in0 ? u_shadow_layer.x : (in1 ? u_shadow_layer.y : u_shadow_layer.z);
  float depth = c.z - (in0 ? u_shadow_bias.x : (in1 ? u_shadow_bias.y : u_shadow_bias.z));
  float sum = 0.0;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) sum += texture(u_shadow_map, vec4(c.xy + (vec2(x, y) - 0.5) * u_shadow_step, layer, depth));
  return 0.25 * sum;
}

vec3 srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 s1 = sqrt(c), s2 = sqrt(s1), s3 = sqrt(s2);
  return mix(12.92 * c, 0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3, step(vec3(0.0031308), c));
}

#ifdef NORMAL_TEXTURE
// The surface normal bent by the normal map, in a tangent frame from the screen-space derivatives
// of position and texture coordinates (glTF files often carry no tangents): the tangent runs
// along u, the bitangent is normal x tangent, as glTF's tangent space has it.
vec3 mapped_normal(vec3 n) {
  vec2 uv = (u_normal_uv * vec3(v_uv, 1.0)).xy;
  vec3 dp1 = dFdx(v_world), dp2 = dFdy(v_world);
  vec2 duv1 = dFdx(uv), duv2 = dFdy(uv);
  float det = duv1.x * duv2.y - duv2.x * duv1.y;
  vec3 t = (duv2.y * dp1 - duv1.y * dp2) * (det < 0.0 ? -1.0 : 1.0);
  t -= n * dot(n, t);
  if (dot(t, t) < 1e-20) return n;  // no texture coordinates to follow
  t = normalize(t);
  vec3 b = cross(n, t);
  vec3 m = texture(u_normal_texture, uv).xyz * 2.0 - 1.0;
  m.xy *= u_normal_scale;
  return normalize(mat3(t, b, n) * m);
}
#endif

vec4 decoded(vec4 texel) { return vec4(texel.rgb * (texel.rgb * (texel.rgb * 0.305306011 + 0.682171111) + 0.012522878), texel.a); }

void main() {
  vec4 base = u_base_colour;
#ifdef BASE_TEXTURE
  base *= decoded(texture(u_base_texture, (u_base_uv * vec3(v_uv, 1.0)).xy));
#endif
#ifdef ALPHA_TEST
  if (base.a < u_alpha_cutoff) discard;
#endif
  vec3 n = normalize(v_normal);
  if (u_double_sided != 0 && !gl_FrontFacing) n = -n;
#ifdef NORMAL_TEXTURE
  n = mapped_normal(n);
#endif
  float n_dot_l = max(dot(n, u_to_sun), 0.0);
  float shadow = n_dot_l > 0.0 ? lit_fraction() : 0.0;
  vec3 ambient = mix(u_ground, u_sky, 0.5 + 0.5 * n.y);
  vec3 colour = base.rgb * (ambient + u_sun * (n_dot_l * shadow));
#ifdef EMISSIVE_TEXTURE
  colour += u_emissive * decoded(texture(u_emissive_texture, (u_emissive_uv * vec3(v_uv, 1.0)).xy)).rgb;
#else
  colour += u_emissive;
#endif
  float distance = length(v_world - u_camera);
#ifdef SKETCH
  colour = sketch_tone(base.rgb, n_dot_l * shadow, distance);
#else
  colour = mix(colour, u_haze, 1.0 - exp(-distance / u_haze_distance));
#endif
#ifdef HIGHLIGHT
  // After the haze and the sketch's paper, so that the selection stands out in every style.
  float facing = max(dot(n, normalize(u_camera - v_world)), 0.0);
  float rim = pow(1.0 - facing, 3.0);
  colour = mix(colour, u_highlight_colour * (0.4 + 0.6 * n_dot_l * shadow), 0.35 * u_highlight);
  colour += u_highlight_colour * rim * 0.8 * u_highlight;
#endif
  frag_colour = vec4(u_linear != 0 ? colour : srgb(colour), u_blend != 0 ? base.a : 1.0);
}
)glsl";

}  // namespace sks::render::shaders
