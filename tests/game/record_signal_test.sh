#!/usr/bin/env bash
# `record` stopped by SIGTERM or SIGINT partway leaves nothing behind: no temporary beside the
# journal it was writing, and no journal; it ends as the signal ends a program (128 + its number).
# Usage: record_signal_test.sh SKETCHSTAGE
set -euo pipefail
cli="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
# 5 million idle ticks (23 hours): seconds of recording, within the longest session.
printf 'at 0 pen down 1 1\nat 5000000 pen up 1 1\n' > long.txt
for signal in TERM INT HUP; do
  "$cli" record --script long.txt --out out.ssrec > /dev/null 2>&1 &
  pid=$!
  for _ in $(seq 200); do
    compgen -G "out.ssrec.tmp-*" > /dev/null && break
    sleep 0.05
  done
  compgen -G "out.ssrec.tmp-*" > /dev/null || { echo "record_signal_test: record never started its journal" >&2; exit 1; }
  kill -s "$signal" "$pid"
  status=0
  wait "$pid" || status=$?
  want=$((128 + $(kill -l "$signal")))
  [ "$status" -eq "$want" ] || { echo "record_signal_test: SIG$signal: exit $status, not $want" >&2; exit 1; }
  if compgen -G "out.ssrec*" > /dev/null; then
    echo "record_signal_test: SIG$signal left $(ls out.ssrec*)" >&2
    exit 1
  fi
done
echo "record_signal_test: SIGTERM, SIGINT and SIGHUP each left nothing behind"
