#!/usr/bin/env bash
# The determinism matrix: journals recorded by each build (g++ -O2, clang++ -O0, and the ASan +
# UBSan build when it is there) must verify tick by tick with every other build, and with glibc's
# FMA/AVX2 code masked, for the drawing demo, the studio scripts and the scripted presentation.
# `verify` exits 1 on the first differing tick, naming it and the components that differ. Expects
# the presets built (tools/test.sh does that).
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A label=([gcc-release]="g++ -O2" [clang-debug]="clang++ -O0" [clang-sanitize]="clang++ ASan+UBSan")
builds=()
for preset in gcc-release clang-debug clang-sanitize; do
  [ -x "build/$preset/game/sketchstage" ] && builds+=("$preset")
done
if [ "${#builds[@]}" -lt 2 ]; then
  echo "cross_build_check: needs at least two built presets, found: ${builds[*]:-none}" >&2
  exit 1
fi
no_fma=glibc.cpu.hwcaps=-AVX2_Usable,-FMA_Usable,-AVX2,-FMA,-FMA4,-AVX
work=build/cross-build
mkdir -p "$work"
site=assets/scenes/demo_site.gltf

# record PRESET KIND SCRIPT OUT: a journal of the script as that build plays it.
record() {
  local bin="build/$1/game/sketchstage"
  rm -f "$4" "$4.start.json"
  case "$2" in
    draw) "$bin" record --script "$3" --out "$4" > /dev/null ;;
    studio) "$bin" studio --script "$3" --headless --record "$4" > /dev/null 2>&1 ;;
    present) "$bin" present "$site" --script "$3" --headless --record "$4" > /dev/null 2>&1 ;;
  esac
}

# verify WHAT JOURNAL [VAR=VALUE...] BIN: prints the verdict; stops the whole check on a divergence.
verify() {
  local what=$1 journal=$2 verdict
  shift 2
  if ! verdict=$(env "$@" verify "$journal" 2>&1 | tail -n 1) || [[ "$verdict" != verified* ]]; then
    echo "$what: $verdict" >&2
    exit 1
  fi
  echo "$what: $verdict"
}

check() {
  local kind=$1 script=$2 name
  name=$(basename "$script" .txt)
  for from in "${builds[@]}"; do record "$from" "$kind" "$script" "$work/$name.$from.ssrec"; done
  for from in "${builds[@]}"; do
    for by in "${builds[@]}"; do
      [ "$from" = "$by" ] && continue
      verify "$name: recorded by ${label[$from]}, verified by ${label[$by]}" "$work/$name.$from.ssrec" "build/$by/game/sketchstage"
    done
  done
  verify "$name: recorded by ${label[${builds[1]}]}, verified by g++ -O2 without FMA/AVX2" "$work/$name.${builds[1]}.ssrec" \
    GLIBC_TUNABLES=$no_fma build/gcc-release/game/sketchstage
}

check draw assets/scripts/demo.txt
for script in assets/scripts/studio_animal.txt assets/scripts/studio_hand.txt assets/scripts/studio_animal_posed.txt \
              assets/scripts/studio_carved.txt; do
  check studio "$script"
done
check present assets/scripts/presentation_walkthrough.txt
check present assets/scripts/presentation_design.txt
echo "the same hash at every tick across: ${builds[*]}, and glibc without FMA/AVX2"
