#pragma once
// Whether a stroke's sample times are the times its samples were made. A device samples at a
// steady rate, at most about 2 kHz; samples that were queued and stamped when a slow loop got to
// them arrive in bursts a fraction of a millisecond apart, with the whole wait in one gap. Their
// speed (Rubine's f12) and, less so, their duration (f13) say nothing about the hand, so the
// recognizer leaves both out for such a stroke and goes by its shape.

#include "systems/recognition/stroke_points.hpp"

namespace sks::recognition {

// Shorter than any real device's sampling period: the fastest pens and mice report at 1 to 2 kHz,
// every 0.5 ms or more.
inline constexpr double burst_interval_ms = 0.25;
// More of the moving intervals than this in bursts: the times are the poller's, not the pen's.
inline constexpr double max_burst_share = 0.1;

bool timing_is_trustworthy(const StrokePoints& points);

}  // namespace sks::recognition
