#!/usr/bin/env bash
# A malicious line is refused while it is read: a JSON-lines stroke of 100 MB (12.5 million points)
# is refused naming its line, within 300 MB of address space for the whole process (ulimit -v)
# and a time limit far beyond what it takes (a hang guard; `gestures train` reads the line in
# about a tenth of a second on the build machine, and the DOM of 13 million points once took 2.2
# GB and two minutes). Usage: bounded_reading_test.sh SKETCHSTAGE
set -euo pipefail
cli="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 - "$work/big.jsonl" <<'PY'
import sys
points = 12_500_000
with open(sys.argv[1], "w") as f:
    f.write('{"gesture":"a","points":[' + "[1,2,3]," * (points - 1) + "[1,2,3]]}\n")
PY
status=0
err="$( (ulimit -v 300000; timeout 20 "$cli" gestures train --data "$work/big.jsonl" --out "$work/set.json") 2>&1 > /dev/null)" || status=$?
[ "$status" -eq 1 ] || { echo "bounded_reading_test: exit $status, not 1: $err" >&2; exit 1; }
grep -q "big.jsonl:1: a line of [0-9]* bytes; a stroke takes at most" <<< "$err" \
  || { echo "bounded_reading_test: not the message wanted: $err" >&2; exit 1; }
[ ! -e "$work/set.json" ] || { echo "bounded_reading_test: a set was written" >&2; exit 1; }
echo "bounded_reading_test: refused: $err"
