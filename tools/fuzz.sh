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
mkdir -p "$work/script" "$work/journal" "$work/contour_document" "$work/gesture_set" "$work/labelled_strokes" "$artifacts"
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

for target in fuzz_script fuzz_journal fuzz_contour_document fuzz_gesture_set fuzz_labelled_strokes; do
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
