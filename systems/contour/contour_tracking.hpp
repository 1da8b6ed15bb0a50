#pragma once
// One tick of a structuring stroke: the previous contour is tracked onto the new iso-line, and
// marching squares over the region where the skeleton changed checks that its topology held
// there. Where it did not (a branch merging into another part, a hole opening or closing), or
// where the tracked chords left the iso-line there (a thin tip moving faster than tracking
// follows), the contour is extracted afresh for this tick, so the loops a stroke shows are
// always those a full extraction would give.

#include <span>

#include "components/contour.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

enum class TrackingOutcome { tracked, extracted_afresh };

// `before` are the edges `contour` was made from, `after` those `field` was built from.
TrackingOutcome follow_skeleton_change(const SkeletonField& field, std::span<const ContourSourceEdge> before,
                                       std::span<const ContourSourceEdge> after, Contour& contour,
                                       const ExtractionSettings& settings = {});

}  // namespace sks::contour
