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

# The contour studio: a studio journal recorded by either build verifies tick by tick with the
# other, and with glibc's FMA/AVX2 code masked. `verify` exits 1 on the first differing tick.
no_fma=glibc.cpu.hwcaps=-AVX2_Usable,-FMA_Usable,-AVX2,-FMA,-FMA4,-AVX
for script in assets/scripts/studio_animal.txt assets/scripts/studio_hand.txt assets/scripts/studio_animal_posed.txt assets/scripts/studio_carved.txt; do
  name=$(basename "$script" .txt)
  rm -f "$work/$name".*.ssrec "$work/$name".*.ssrec.start.json
  "$gcc_bin" studio --script "$script" --record "$work/$name.gcc.ssrec" > /dev/null 2>&1
  "$clang_bin" studio --script "$script" --record "$work/$name.clang.ssrec" > /dev/null 2>&1
  by_clang=$("$clang_bin" verify "$work/$name.gcc.ssrec" 2> /dev/null)
  by_gcc=$("$gcc_bin" verify "$work/$name.clang.ssrec" 2> /dev/null)
  without_fma=$(GLIBC_TUNABLES=$no_fma "$gcc_bin" verify "$work/$name.clang.ssrec" 2> /dev/null)
  echo "$name: recorded by g++ -O2, verified by clang++ -O0: $by_clang"
  echo "$name: recorded by clang++ -O0, verified by g++ -O2: $by_gcc"
  echo "$name: verified by g++ -O2 without FMA/AVX2: $without_fma"
done
