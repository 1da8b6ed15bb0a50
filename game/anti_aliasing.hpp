#pragma once
// What --msaa means where frames are drawn: 0 (not given) is 4 samples a pixel, except in a live
// window on a software renderer such as llvmpipe, where 4 samples halve the frame rate (15.8
// against 30.4 frames a second for the walkthrough under Xvfb) and a window gets one; a number
// given is taken everywhere.

#include "engine/platform/glfw_window.hpp"

namespace sks::game {

inline constexpr int default_samples = 4;

// Samples a pixel for frames drawn off-screen.
inline int frame_samples(int msaa) { return msaa == 0 ? default_samples : msaa; }

// Sets a window's samples from --msaa.
inline void set_window_samples(platform::WindowOptions& options, int msaa) {
  options.samples = frame_samples(msaa);
  options.samples_on_software_renderer = msaa != 0;
}

}  // namespace sks::game
