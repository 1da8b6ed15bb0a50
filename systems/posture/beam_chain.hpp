#pragma once
// The posturing branch as a chain of beams (seed 000 §4.3): each edge is a beam rigidly joined to
// its neighbours, its section a trapezoid whose bases are the end weights; the tail beam is clamped
// and the tool pushes the head with a force proportional to its motion since the last tick.
//
// The solve is linear in the number of beams. The bending moment about a point x of the chain is
// M(x) = (b_0 - x) x C; each beam turns by the integral of M / EI along it (Simpson's rule), with
// I = w^3 / 12 for the local width w; the beams are then laid out again from the tail, each turned
// by the bending between it and the tail. A push along a beam stretches or shrinks it a little.
// EI is scaled so that a branch as wide as `reference_width` follows the tool about 1:1: a wider
// branch bends less (the cube of the width), so the user feels its weight; no branch moves more
// than the tool. Rotations use the half-angle-tangent form, so no libm function is needed.

#include <span>
#include <vector>

#include <glm/vec2.hpp>

namespace sks::posture {

struct BeamSettings {
  double reference_width = 30.0;  // pixels: a branch at most this wide follows the tool about 1:1
  double axial_gain = 0.5;        // how much of a push along the branch becomes extension
};

// `chain[0]` is the head b_0, `chain.back()` the clamped tail; `weights` are the nodes' widths.
// Returns the chain after the head was pushed by `push` (pixels).
std::vector<glm::vec2> bend_chain(std::span<const glm::vec2> chain, std::span<const float> weights, glm::vec2 push,
                                  const BeamSettings& settings = {});

}  // namespace sks::posture
