#!/bin/bash
# A gravity-driven DEM tool (granularChute, granularSilo) stopped by
# SIGINT/SIGTERM must still write its summary JSON (marked incomplete, with
# the steps it ran), the time series and the profiles, and exit 130.
#   interruptGravityTool.sh <tool> <signal: INT|TERM> <phase shown in the progress line>
#                           <results field that must be > 0> [tool arguments...]
set -euo pipefail
tool=$1 signal=$2 phase=$3 field=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The arguments make the run far longer than the signal's delay.
"$tool" "$@" --json "$work/run.json" --csv "$work/run.csv" --profiles "$work/profiles.csv" 2> "$work/stderr" &
pid=$!
for _ in $(seq 600); do
    grep -q "$phase" "$work/stderr" 2>/dev/null && break
    sleep 0.1
done
grep -q "$phase" "$work/stderr" || { echo "FAIL: no '$phase' progress within 60 s"; kill -9 $pid; exit 1; }
sleep 1
kill -s "$signal" $pid
for _ in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
if kill -0 $pid 2>/dev/null; then echo "FAIL: still running 10 s after SIG$signal"; kill -9 $pid; exit 1; fi
status=0
wait $pid || status=$?
[ "$status" -eq 130 ] || { echo "FAIL: exit status $status, expected 130"; cat "$work/stderr"; exit 1; }
[ -s "$work/run.csv" ] && [ -s "$work/profiles.csv" ] || { echo "FAIL: time series or profiles missing"; exit 1; }
/usr/bin/python3 - "$work/run.json" "$work/run.csv" "$field" <<'PY'
import json, sys
summary = json.load(open(sys.argv[1]))
rows = sum(1 for _ in open(sys.argv[2])) - 1
field = sys.argv[3]
assert summary["metadata"]["complete"] is False, "summary not marked incomplete"
assert summary["metadata"]["run_steps"] > 0 and rows > 0, "nothing kept"
assert summary["results"][field] > 0, "no averaged %s" % field
print("PASS: interrupted: complete = false, %d steps, %d time-series rows, %s = %s"
      % (summary["metadata"]["run_steps"], rows, field, summary["results"][field]))
PY
