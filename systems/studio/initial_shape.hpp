#pragma once
// A new document's shape: an ellipse-like oval centred in the 1280x720 canvas, whose skeleton is
// one segment on its major axis, so that the first symmetry axis already exists (seed 000 §3).

#include "components/skeleton.hpp"

namespace sks::contour {

inline constexpr float initial_half_length = 140.0f;  // half the skeleton segment, pixels
inline constexpr float initial_weight = 90.0f;        // the oval's half-height, pixels

inline Skeleton initial_skeleton() {
  Skeleton s;
  s.nodes = {{{640.0f - initial_half_length, 360.0f}, initial_weight},
             {{640.0f + initial_half_length, 360.0f}, initial_weight}};
  s.edges = {{0, 1, 0}};
  s.revision = 1;
  return s;
}

}  // namespace sks::contour
