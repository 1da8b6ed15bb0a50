#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for a bounded time on the seed
# corpus. Usage: tools/fuzz.sh [seconds per target, default 30]. A crash leaves its input in
# build/fuzz-artifacts/ and makes this script fail.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
cmake --preset clang-fuzz > /dev/null
cmake --build --preset clang-fuzz
cmake --build --preset gcc-release --target sketchstage > /dev/null

work=build/fuzz-corpus
artifacts=build/fuzz-artifacts
mkdir -p "$work/script" "$work/journal" "$work/contour_document" "$work/gesture_set" "$work/labelled_strokes" "$work/scene" \
  "$work/hid_descriptor" "$work/hid_recording" "$work/capture_track" "$work/device_table" "$artifacts"
cp tools/fuzz/corpus/contour_document/* "$work/contour_document/"
# Stroke seeds: three made-up gestures, two strokes each; the gesture-set seed is trained from
# them, so it always matches the current format.
for i in 0 1; do
  echo "{\"gesture\": \"right\", \"points\": [[10, $((50 + i)), 0], [40, 50, 10], [70, 51, 20], [100, 50, 30]]}"
  echo "{\"gesture\": \"down\", \"subject\": \"seed\", \"points\": [[$((40 + i)), 10, 0], [40, 40, 10], [41, 70, 20], [40, 100, 30]]}"
  echo "{\"gesture\": \"v\", \"speed\": \"fast\", \"points\": [[10, 10, 0], [$((30 + i)), 60, 10], [50, 10, 20]]}"
done > "$work/labelled_strokes/seed.jsonl"
build/gcc-release/game/sketchstage gestures train --data "$work/labelled_strokes/seed.jsonl" --out "$work/gesture_set/seed.json" > /dev/null
cp tools/fuzz/corpus/script/* assets/scripts/*.txt "$work/script/"
# Journal seeds are recorded from the shipped scripts, so they always match the current format;
# inputs that once failed stay in the corpus, so every run tries them again.
cp tools/fuzz/corpus/journal/* "$work/journal/"
for script in tools/fuzz/corpus/script/*.txt assets/scripts/*.txt; do
  build/gcc-release/game/sketchstage record --script "$script" --out "$work/journal/$(basename "$script" .txt).ssrec" > /dev/null
done

# HID seeds: a made-up pen-as-mouse tablet and a digitizer pen with tilt, as raw descriptors and as
# captures; with ../shared there, its real captures (read in place, copied only into build/).
mouse_pen="05 01 09 02 a1 01 85 09 09 01 a1 00 05 09 19 01 29 03 15 00 25 01 95 03 75 01 81 02 95 05 81 01 05 01 09 30 09 31 26 ff 7f 95 02 75 10 81 02 05 0d 09 30 26 ff 03 95 01 75 10 81 02 c0 c0"
digitizer_pen="05 0d 09 02 a1 01 85 02 09 20 a1 00 09 42 09 44 09 3c 09 45 09 32 15 00 25 01 75 01 95 05 81 02 95 03 81 03 a4 05 01 09 30 09 31 26 ff 7f 75 10 95 02 81 02 b4 05 0d 09 30 26 ff 0f 95 01 81 02 09 3d 09 3e 16 d8 dc 26 28 23 55 0e 65 14 95 02 81 02 c0 c0"
hex_to_bytes() { for b in $1; do printf "\\x$b"; done; }
hex_to_bytes "$mouse_pen" > "$work/hid_descriptor/mouse_pen.bin"
hex_to_bytes "$digitizer_pen" > "$work/hid_descriptor/digitizer_pen.bin"
printf 'N: mouse pen\nI: 3 28bd 0075\nR: %s %s\nE: 000001.500000 8 09 01 ff 3f ff 7f ff 01\nE: 000001.504000 2 05 00\n' \
  "$(echo $mouse_pen | wc -w)" "$mouse_pen" > "$work/hid_recording/mouse_pen.hid"
printf 'N: digitizer pen\nI: 18 056a 5087\nR: %s %s\nE: 000000.000100 12 02 11 00 40 00 20 00 08 94 11 48 f4\nE: 000000.200000 12 02 00 00 40 00 20 00 00 00 00 00 00\n' \
  "$(echo $digitizer_pen | wc -w)" "$digitizer_pen" > "$work/hid_recording/digitizer_pen.hid"
if [ -d ../shared/data/hid/devices ]; then
  for f in ../shared/data/hid/devices/hidtools_*.hid ../shared/data/hid/devices/uclogic_v2_*.hid; do
    head -n 300 "$f" > "$work/hid_recording/$(basename "$f")"
  done
fi
# Capture tracks start from the same captures; the device table from the shipped one.
cp "$work/hid_recording/"* "$work/capture_track/"
cp assets/tablets/devices.txt "$work/device_table/"

# Scene seeds: a one-quad scene with its buffer in a data: URI (the fuzzer reads no files), with a
# camera, a sun, sketchstage extras and a site with a time to study; and the shipped demo site's
# JSON (its buffer is refused).
cat > "$work/scene/quad.gltf" <<SCENE
{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1,2],"extras":{"sketchstage":{"site":{"latitude":48.85,"longitude":2.35,"utc_offset_hours":2,"north_deg":10,"time":"2026-06-21T15:00"}}}}],
 "nodes":[{"name":"tower","mesh":0,"translation":[10,0,0],"extras":{"sketchstage":{"importance":7,"deformation":{"stretch":1.2,"bumps":[{"height":0.5,"extent":0.2,"amount":0.3}]},
   "drawn":{"kind":"footprint","metres_per_pixel":0.125,"height":30,"origin_pixel":[640,360],"document":{"format":"sketchstage-contour","version":1,
   "skeleton":{"nodes":[{"x":600,"y":360,"w":60},{"x":680,"y":360,"w":60}],"edges":[{"a":0,"b":1,"rank":0}]},"contours":[]}}}}},
  {"name":"view","camera":0,"rotation":[0,0.38268343,0,0.92387953]},
  {"name":"sun","rotation":[-0.70710678,0,0,0.70710678],"extensions":{"KHR_lights_punctual":{"light":0}}}],
 "cameras":[{"type":"perspective","perspective":{"yfov":0.8,"znear":0.1}}],
 "extensions":{"KHR_lights_punctual":{"lights":[{"type":"directional","intensity":3}]}},
 "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],
 "buffers":[{"byteLength":60,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAACAPwAAgD8AAAAAAAAAAAAAgD8AAAAAAAABAAIAAAACAAMA"}]}
SCENE
cp assets/scenes/demo_site.gltf "$work/scene/"
# A textured quad: coordinates, a MASK material with emission, a sampler and a 2x2 PNG in a data: URI.
cat > "$work/scene/textured.gltf" <<SCENE
{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":"wall","mesh":0}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":2},"indices":1,"material":0}]}],
 "materials":[{"pbrMetallicRoughness":{"baseColorFactor":[1,1,1,0.8],"baseColorTexture":{"index":0,"extensions":{"KHR_texture_transform":{"offset":[0.5,0],"rotation":0.3,"scale":[2,2]}}}},"alphaMode":"MASK","alphaCutoff":0.4,"doubleSided":true,"emissiveFactor":[0.2,0.1,0]}],
 "textures":[{"source":0,"sampler":0}],"samplers":[{"wrapS":33071,"wrapT":33648}],
 "images":[{"uri":"data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAEUlEQVR4nGP4z8AAQg0MMAYAPlkG+8Dk/nsAAAAASUVORK5CYII="}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"},{"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12},{"buffer":0,"byteOffset":60,"byteLength":32}],
 "buffers":[{"byteLength":92,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAACAPwAAgD8AAAAAAAAAAAAAgD8AAAAAAAABAAIAAAACAAMAAAAAAAAAgD8AAIA/AACAPwAAgD8AAAAAAAAAAAAAAAA="}]}
SCENE

# The JSON locator and the mesh adder start from the same scenes.
mkdir -p "$work/json_span" "$work/mesh_adder"
cp "$work/scene/"*.gltf "$work/json_span/"
cp "$work/scene/"*.gltf "$work/mesh_adder/"

# Every fuzz target in tools/fuzz runs: one whose source is there but whose binary was not built
# fails here by name rather than as "command not found".
for source in tools/fuzz/fuzz_*.cpp; do
  target="$(basename "$source" .cpp)"
  binary="build/clang-fuzz/tools/fuzz/$target"
  if [ ! -x "$binary" ]; then
    echo "fuzz: $target was not built (is it a dependency of fuzz_targets in tools/fuzz/CMakeLists.txt?)" >&2
    exit 1
  fi
  corpus="$work/${target#fuzz_}"
  mkdir -p "$corpus"
  log="$artifacts/$target.log"
  echo "fuzz: $target for ${seconds}s"
  status=0
  "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$artifacts/$target-" -print_final_stats=1 "$corpus" > "$log" 2>&1 || status=$?
  grep -E 'stat::number_of_executed_units|ERROR|SUMMARY' "$log" || true
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $target failed (exit $status); its log is $log, failing inputs: $(ls "$artifacts/$target-"* 2> /dev/null)" >&2
    exit 1
  fi
done
echo "fuzz: no failures"
