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
mkdir -p "$work/script" "$work/journal" "$work/contour_document" "$work/gesture_set" "$work/labelled_strokes" "$work/scene" "$artifacts"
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

# Scene seeds: a one-quad scene with its buffer in a data: URI (the fuzzer reads no files), with a
# camera, a sun and sketchstage extras; and the shipped demo site's JSON (its buffer is refused).
cat > "$work/scene/quad.gltf" <<SCENE
{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1,2]}],
 "nodes":[{"name":"tower","mesh":0,"translation":[10,0,0],"extras":{"sketchstage":{"importance":7,"deformation":{"stretch":1.2,"bumps":[{"height":0.5,"extent":0.2,"amount":0.3}]}}}},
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

for target in fuzz_script fuzz_journal fuzz_contour_document fuzz_gesture_set fuzz_labelled_strokes fuzz_scene; do
  corpus="$work/${target#fuzz_}"
  log="$artifacts/$target.log"
  echo "fuzz: $target for ${seconds}s"
  status=0
  "build/clang-fuzz/tools/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$artifacts/$target-" -print_final_stats=1 "$corpus" > "$log" 2>&1 || status=$?
  grep -E 'stat::number_of_executed_units|ERROR|SUMMARY' "$log" || true
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $target failed (exit $status); its log is $log, failing inputs: $(ls "$artifacts/$target-"* 2> /dev/null)" >&2
    exit 1
  fi
done
echo "fuzz: no failures"
