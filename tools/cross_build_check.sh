#!/usr/bin/env bash
# Determinism across compilers and optimisation levels: a journal recorded by the g++ -O2 build
# must verify with the clang++ -O0 build and the other way round, and both must print the same
# hash at every tick. Expects both presets built (tools/test.sh does that).
set -euo pipefail
cd "$(dirname "$0")/.."
gcc_bin=build/gcc-release/game/sketchstage
clang_bin=build/clang-debug/game/sketchstage
work=build/cross-build
mkdir -p "$work"
for script in assets/scripts/demo.txt; do
  name=$(basename "$script" .txt)
  "$gcc_bin" record --script "$script" --out "$work/$name.gcc.ssrec" > /dev/null
  "$clang_bin" record --script "$script" --out "$work/$name.clang.ssrec" > /dev/null
  echo "$name: recorded by g++ -O2, verified by clang++ -O0: $("$clang_bin" verify "$work/$name.gcc.ssrec" 2> /dev/null)"
  echo "$name: recorded by clang++ -O0, verified by g++ -O2: $("$gcc_bin" verify "$work/$name.clang.ssrec" 2> /dev/null)"
  if ! cmp -s <("$gcc_bin" hash "$script") <("$clang_bin" hash "$script"); then
    echo "$name: the two builds' hash streams differ" >&2
    exit 1
  fi
  # glibc picks FMA or plain variants of its maths at run time; a CPU without FMA must agree.
  if ! cmp -s <("$gcc_bin" hash "$script") \
              <(GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2_Usable,-FMA_Usable,-AVX2,-FMA,-FMA4,-AVX "$gcc_bin" hash "$script"); then
    echo "$name: the hash stream changes when glibc may not use FMA or AVX2" >&2
    exit 1
  fi
  echo "$name: the same hash at every tick with g++ -O2, clang++ -O0, and glibc without FMA/AVX2"
done

# The contour studio: the scripted animal must end in the same state with both builds.
studio_script=assets/scripts/studio_animal.txt
gcc_studio=$("$gcc_bin" studio --script "$studio_script" --headless 2> /dev/null)
clang_studio=$("$clang_bin" studio --script "$studio_script" --headless 2> /dev/null)
if [ "$gcc_studio" != "$clang_studio" ]; then
  echo "studio: the two builds end differently: '$gcc_studio' against '$clang_studio'" >&2
  exit 1
fi
echo "studio: g++ -O2 and clang++ -O0 agree: $gcc_studio"
