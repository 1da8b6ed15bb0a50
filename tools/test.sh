#!/usr/bin/env bash
# Builds sketchstage with g++ -O2, with clang++ -O0, and with clang++ under AddressSanitizer,
# LeakSanitizer and UndefinedBehaviorSanitizer; runs the whole test suite under each; checks that
# journals recorded by each build verify with every other (the determinism matrix); and fuzzes the
# parsers for a bounded time. Installs the Debian packages it needs first. Exit 0 only if all pass.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-debian.sh
jobs="$(nproc)"
for preset in gcc-release clang-debug clang-sanitize; do
  echo "== $preset: build"
  cmake --preset "$preset" > /dev/null
  cmake --build --preset "$preset"
  echo "== $preset: test"
  ctest --preset "$preset" -j "$jobs"
done
echo "== the determinism matrix: journals across the three builds"
bash tools/cross_build_check.sh
echo "== fuzz"
bash tools/fuzz.sh "${SKETCHSTAGE_FUZZ_SECONDS:-30}"
echo "all checks passed"
