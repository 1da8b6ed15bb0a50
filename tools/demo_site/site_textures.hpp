#pragma once
// The demo site's generated textures, as palette images (palette_png.hpp): every one drawn from
// integer arithmetic and a seeded Prng, so the shipped bytes never change.

#include "tools/demo_site/palette_png.hpp"

namespace sks::demo_site {

// Bays and storeys per repeat of the facade textures; a bay is 3 m wide, a storey 3.2 m high.
inline constexpr int facade_bays = 4;
inline constexpr float bay_width = 3.0f;
inline constexpr float storey_height = 3.2f;

// 4 x 4 bays of a concrete facade: a floor slab, a framed window showing the sky, blinds at
// different heights.
PaletteImage facade_texture();
// The same bays' windows that are lit at night, warm on black (an emissive texture).
PaletteImage facade_lights_texture();
// 4 x 4 panels of a glass curtain wall: blue glass, silver mullions, a darker spandrel.
PaletteImage curtain_wall_texture();
// 6 x 6 m of lawn: patches of greens.
PaletteImage lawn_texture();
// A clay tennis court with its white lines, for a 24 x 11 m quad.
PaletteImage court_texture();
// 1 x 1 m of pool tiles: four by four, with grout.
PaletteImage pool_tiles_texture();

}  // namespace sks::demo_site
