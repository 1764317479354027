#!/bin/bash
# granularShear stopped by SIGINT/SIGTERM must still write its summary JSON,
# marked incomplete, and exit 130 -- both while shearing (with the samples it
# has) and while still compressing (no samples).
#   interrupt.sh <granularShear> <phase: shear|compress> <signal: INT|TERM>
set -euo pipefail
shear=$1 phase=$2 signal=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Long enough that it cannot finish before the signal arrives (a short
# compression when the signal is meant for the shear).
compression=2000
[ "$phase" = compress ] && compression=2000000
"$shear" --particles 500 --strain 1000 --transient 0 --compression-steps $compression --json "$work/run.json" \
    --csv "$work/run.csv" 2> "$work/stderr" &
pid=$!
# Progress lines name the phase ("compress ..." / "shear ..."): signal once it shows.
for _ in $(seq 600); do
    grep -q "$phase" "$work/stderr" 2>/dev/null && break
    sleep 0.1
done
grep -q "$phase" "$work/stderr" || { echo "FAIL: no '$phase' progress within 60 s"; kill -9 $pid; exit 1; }
kill -s "$signal" $pid
# It must stop promptly, not after finishing the phase.
for _ in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
if kill -0 $pid 2>/dev/null; then echo "FAIL: still running 10 s after SIG$signal"; kill -9 $pid; exit 1; fi
status=0
wait $pid || status=$?
[ "$status" -eq 130 ] || { echo "FAIL: exit status $status, expected 130"; cat "$work/stderr"; exit 1; }
/usr/bin/python3 - "$work/run.json" "$phase" <<'PY'
import json, sys
summary = json.load(open(sys.argv[1]))
complete, samples = summary["metadata"]["complete"], summary["results"]["samples"]
assert complete is False, "summary not marked incomplete"
if sys.argv[2] == "shear":
    assert samples > 0, "interrupted while shearing but no samples kept"
else:
    assert samples == 0, "interrupted while compressing but %d samples" % samples
print("PASS: %s interrupted while %sing: complete = false, %d samples" % (sys.argv[1], sys.argv[2], samples))
PY
