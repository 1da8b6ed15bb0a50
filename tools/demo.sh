#!/usr/bin/env bash
# The demo: builds sketchstage and replays the shipped drawing session. With a display it plays
# in a window; without one it renders the frames headless into out/demo-frames. Either way it
# then records the session to a journal and verifies it, tick by tick.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-debian.sh
cmake --preset gcc-release > /dev/null
cmake --build --preset gcc-release --target sketchstage
bin=build/gcc-release/game/sketchstage
demo=assets/scripts/demo.txt
mkdir -p out
if [ -n "${DISPLAY:-}" ] && "$bin" replay "$demo"; then
  :
else
  [ -n "${DISPLAY:-}" ] && echo "demo: the window could not open; rendering headless instead" >&2
  "$bin" replay "$demo" --headless --frames out/demo-frames --every 30
  echo "demo: no display, so the frames are PNG files in out/demo-frames (the last is frame_000524.png)"
fi
"$bin" record --script "$demo" --out out/demo.ssrec
"$bin" verify out/demo.ssrec
