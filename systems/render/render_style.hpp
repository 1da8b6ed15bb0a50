#pragma once
// The look of the canvas. Linear 0..1 RGB(A).

namespace sks::render::style {

struct Rgb {
  float r, g, b;
};
struct Rgba {
  float r, g, b, a;
};

inline constexpr Rgb paper{0.97f, 0.96f, 0.93f};
inline constexpr Rgb ink{0.10f, 0.12f, 0.16f};
inline constexpr Rgb letterbox{0.80f, 0.80f, 0.79f};  // framebuffer outside the canvas

inline constexpr Rgba pointer_ring{0.16f, 0.42f, 0.82f, 0.90f};
inline constexpr float pointer_ring_radius = 6.0f;  // canvas pixels
inline constexpr Rgba eraser_ring{0.82f, 0.30f, 0.22f, 0.90f};
inline constexpr float eraser_ring_radius = 14.0f;
inline constexpr float ring_half_thickness = 0.75f;
// A posturing drag's new contour, over the unchanged one until the pen lifts.
inline constexpr Rgb ghost{0.30f, 0.50f, 0.88f};
inline constexpr float ghost_half_width = 1.25f;
// Where a posturing stroke would grab the contour.
inline constexpr Rgba grab_ring{0.90f, 0.52f, 0.10f, 0.95f};
inline constexpr float grab_ring_radius = 5.0f;
// The contour studio's outline, in canvas pixels.
inline constexpr float contour_half_width = 1.5f;

// The studio's overlays (D: skeleton, W: codons). Capsule colours compose by GL_MIN too, so they
// are darker than paper in every channel. Ranks from the most predominant down.
inline constexpr Rgb rank_colours[] = {{0.16f, 0.36f, 0.80f}, {0.10f, 0.58f, 0.56f}, {0.84f, 0.50f, 0.12f}, {0.72f, 0.22f, 0.50f}};
inline constexpr Rgba node_disc{0.16f, 0.36f, 0.80f, 0.35f};
inline constexpr Rgb carving_edge{0.82f, 0.20f, 0.16f};
inline constexpr float skeleton_half_width = 1.25f;
inline constexpr float label_height = 10.0f;
inline constexpr Rgb codon_convex_maximum{0.80f, 0.16f, 0.14f};   // M+
inline constexpr Rgb codon_concave_minimum{0.16f, 0.36f, 0.80f};  // m-
inline constexpr Rgb codon_convex_minimum{0.12f, 0.56f, 0.24f};   // m+
inline constexpr Rgb codon_concave_maximum{0.56f, 0.22f, 0.66f};  // M-
inline constexpr float word_height = 16.0f;

// The presentation scene (linear; the scene's shader writes sRGB).
inline constexpr Rgb sky{0.52f, 0.68f, 0.90f};                 // the background
inline constexpr Rgb sky_light{0.34f, 0.40f, 0.50f};           // hemisphere term from above
inline constexpr Rgb ground_light{0.16f, 0.14f, 0.11f};        // and from below (bounced)
inline constexpr float reference_sun_lux = 3.0f;               // KHR_lights_punctual intensity drawn at full sun
inline constexpr Rgb selection{1.0f, 0.55f, 0.12f};            // the selected building's tint and rim
// The outlined and sketch styles' lines, and the sketch's hatching.
inline constexpr Rgba outline{0.008f, 0.008f, 0.01f, 1.0f};
inline constexpr Rgba sketch_line{0.02f, 0.018f, 0.016f, 0.8f};
inline constexpr Rgb graphite{0.09f, 0.085f, 0.08f};
inline constexpr int selection_fade_ticks = 12;                // the highlight fades in over these
// The HUD line, in framebuffer pixels at a 720-pixel-high frame (it scales with the height).
inline constexpr float hud_text_height = 16.0f;
inline constexpr float hud_margin = 10.0f;
inline constexpr float hud_padding = 6.0f;
inline constexpr float hud_half_width = 1.0f;

// Strokes are drawn with GL_MIN blending, which composes exactly only for ink darker than paper
// in every channel.
static_assert(ink.r <= paper.r && ink.g <= paper.g && ink.b <= paper.b);

}  // namespace sks::render::style
