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
mkdir -p "$work/script" "$work/journal" "$artifacts"
cp tools/fuzz/corpus/script/* assets/scripts/*.txt "$work/script/"
# Journal seeds are recorded from the shipped scripts, so they always match the current format.
for script in tools/fuzz/corpus/script/*.txt assets/scripts/*.txt; do
  build/gcc-release/game/sketchstage record --script "$script" --out "$work/journal/$(basename "$script" .txt).ssrec" > /dev/null
done

for target in fuzz_script fuzz_journal; do
  corpus="$work/${target#fuzz_}"
  echo "fuzz: $target for ${seconds}s"
  "build/clang-fuzz/tools/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$artifacts/$target-" -print_final_stats=1 "$corpus" 2>&1 | grep -E 'stat::number_of_executed_units|ERROR|SUMMARY' || true
  if ls "$artifacts/$target-"* > /dev/null 2>&1; then
    echo "fuzz: $target found a failing input: $(ls "$artifacts/$target-"*)" >&2
    exit 1
  fi
done
echo "fuzz: no failures"
