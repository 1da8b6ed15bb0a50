#!/usr/bin/env bash
# The demo: builds sketchstage and plays the shipped presentation of the demo site (a scripted
# walkthrough: buildings selected and stretched, bent, twisted, inflated and deflated by pen
# gestures, the camera swinging between viewpoints). With a display it plays in a window; without
# one it renders the frames headless into out/presentation-frames. Either way it records the
# presentation to a journal and verifies it tick by tick, and saves and renders the presented site.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-debian.sh
cmake --preset gcc-release > /dev/null
cmake --build --preset gcc-release --target sketchstage
bin=build/gcc-release/game/sketchstage
script=assets/scripts/presentation_walkthrough.txt
mkdir -p out
# A copy of the site, so that the presented one is saved beside its buffer without touching assets/.
cp assets/scenes/demo_site.gltf assets/scenes/demo_site.bin out/
site=out/demo_site.gltf
present=("$bin" present "$site" --script "$script" --record out/presentation.ssrec --save out/presented.gltf)
if [ -n "${DISPLAY:-}" ] && "${present[@]}"; then
  :
else
  [ -n "${DISPLAY:-}" ] && echo "demo: the window could not open; rendering headless instead" >&2
  rm -rf out/presentation-frames
  "${present[@]}" --headless --frames out/presentation-frames --every 10
  echo "demo: no display, so the frames are PNG files in out/presentation-frames (the last is frame_001080.png)"
fi
"$bin" verify out/presentation.ssrec
"$bin" render out/presented.gltf --viewpoint 0 --out out/presented.png
echo "demo: the presented site is out/presented.gltf, rendered from the entrance in out/presented.png"
