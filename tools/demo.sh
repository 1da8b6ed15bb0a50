#!/usr/bin/env bash
# The demo: builds sketchstage and plays the shipped presentation of the demo site (a scripted
# walkthrough: buildings selected and stretched, bent, twisted, inflated and deflated by pen
# gestures, the camera swinging between viewpoints). With a display it plays in a window; without
# one it renders the frames headless into out/presentation-frames. Either way it records the
# presentation to a journal and verifies it tick by tick, and saves and renders the presented site.
# What apt-get and the build print goes to out/demo-setup.log, shown only if a step fails.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p out
log=out/demo-setup.log
: > "$log"

# Runs a step with its output in the log; on a terminal, one line that follows its progress.
run_logged() {
  local title="$1"
  shift
  echo "== $title" >> "$log"
  local status=0
  { "$@" 2>&1 || echo "::failed $?"; } | tee -a "$log" | while IFS= read -r line; do
    [ -t 1 ] || continue
    if [[ "$line" =~ ^\[([0-9]+)/([0-9]+)\] ]]; then
      printf '\r\033[K%s: step %s of %s' "$title" "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]}"
    else
      printf '\r\033[K%s: %.70s' "$title" "$line"
    fi
  done
  [ -t 1 ] && printf '\r\033[K'
  if grep -q '^::failed' <(sed -n "/^== $title\$/,\$p" "$log"); then
    echo "demo: $title failed; its output:" >&2
    sed -n "/^== $title\$/,\$p" "$log" >&2
    exit 1
  fi
  echo "demo: $title done"
}

missing="$(bash tools/setup-debian.sh --missing)"
if [ -n "$missing" ]; then
  echo "demo: installing $(wc -l <<< "$missing") Debian 12 packages with apt-get (through sudo unless root):"
  echo "      $(tr '\n' ' ' <<< "$missing")"
  echo "      with their dependencies about 400 MB on a bare machine (compilers, CMake, GLFW, OpenImageIO,"
  echo "      Mesa's OSMesa and EGL, hidapi, Xvfb). Then the first build takes about ten minutes on two cores."
else
  echo "demo: the Debian packages are all installed; building (about ten minutes the first time on two cores, seconds after)"
fi
echo "demo: apt-get's and the build's output go to $log"
[ -z "$missing" ] || run_logged "installing packages" bash tools/setup-debian.sh
run_logged "configuring" cmake --preset gcc-release
run_logged "building" cmake --build --preset gcc-release --target sketchstage

bin=build/gcc-release/game/sketchstage
script=assets/scripts/presentation_walkthrough.txt
# A copy of the site, so that the presented one is saved beside its buffer without touching assets/.
cp assets/scenes/demo_site.gltf assets/scenes/demo_site.bin out/
site=out/demo_site.gltf
present=("$bin" present "$site" --script "$script" --record out/presentation.ssrec --save out/presented.gltf)
echo "demo: playing the walkthrough (18 seconds)"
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
