#!/usr/bin/env bash
# Frames per second and p50 / p99 frame times of the demo site on a GPU server with no display:
# EGL on the GPU, 1920x1080, MSAA 4x, a 4096x4096 shadow map, each style (the outlined one is the
# issue's "everything on"). Builds what it needs first. Usage: tools/bench/gpu_frames.sh [frames]
set -euo pipefail
cd "$(dirname "$0")/../.."
frames="${1:-600}"
cmake --preset gcc-release > /dev/null
cmake --build --preset gcc-release --target sketchstage_frame_times > /dev/null
for style in shaded outlined sketch; do
  build/gcc-release/tools/bench/sketchstage_frame_times --gl egl --size 1920x1080 --msaa 4 --shadow-map 4096 \
    --style "$style" --frames "$frames"
done
