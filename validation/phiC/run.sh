#!/bin/bash
# Reproduces Table I (phiC(mu)) and Table II of Chialvo, Sun & Sundaresan (2012)
# from our own DEM: granularSweep -> granularShear -> results.csv -> granularFit.
#
#   validation/phiC/run.sh            full: mu = 0, 0.1, 0.3, 0.5, 1.0 (designed for < 2 h on 2 cores)
#   validation/phiC/run.sh --quick    CI: mu = 0.5, 12 small states (a few minutes)
#
# Options: --jobs N (default 2), --output DIR (default validation/phiC/output-{full,quick}).
# Rerunning resumes: finished states are skipped (granularSweep). Needs the
# binaries in platforms/bin (cmake --build ... --target granularShear granularSweep granularFitApp).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=$root/platforms/bin
mode=full
jobs=2
output=
while [ $# -gt 0 ]; do
    case "$1" in
        --quick) mode=quick ;;
        --jobs) jobs=$2; shift ;;
        --output) output=$2; shift ;;
        *) echo "usage: $0 [--quick] [--jobs N] [--output DIR]" >&2; exit 64 ;;
    esac
    shift
done
output=${output:-$here/output-$mode}
mkdir -p "$output"
for tool in granularShear granularSweep granularFit; do
    [ -x "$bin/$tool" ] || { echo "run.sh: $bin/$tool is missing; build it first" >&2; exit 1; }
done

# The volume fractions are one uniform grid for every mu, chosen without the
# paper's phiC (the fit must find phiC, not be told where to look).
grid() { /usr/bin/python3 -c "import sys; a, b, h = map(float, sys.argv[1:]); n = int(round((b - a) / h)); print(','.join('%.4f' % (a + i * h) for i in range(n + 1)))" "$@"; }
if [ "$mode" = quick ]; then
    frictions=(0.5)
    phis=$(grid 0.56 0.61 0.01)
    rates=1e-3,1e-2
    particles=500
    strain=2
    transient=0.5
    # 6 low-rate states: etaS only; the shape of etaHard(I) and the softness stay the paper's.
    fitOptions=(--hard-rate-max 1e-3 --fix-hard-shape --fix-softness)
else
    frictions=(0 0.1 0.3 0.5 1.0)
    phis=$(grid 0.556 0.652 0.004)
    rates=1e-4,1e-3,1e-2,1e-1,3e-1
    particles=1000
    strain=4
    transient=1
    fitOptions=(--hard-rate-max 1e-4)
fi

start=$(date +%s)
for mu in "${frictions[@]}"; do
    echo "run.sh: mu = $mu, phi = $phis, gammaHat = $rates, N = $particles, strain = $strain" >&2
    # Exit status 2 = some states failed: they are listed above and rerun next time; fit what there is.
    "$bin/granularSweep" --mu "$mu" --phi "$phis" --shear-rate "$rates" --particles "$particles" \
        --strain "$strain" --engine-args="--transient,$transient" --jobs "$jobs" \
        --output "$output/results.csv" || [ $? -eq 2 ]
done
sweepSeconds=$(( $(date +%s) - start ))

reportMu=${frictions[-1]}
[ "$mode" = full ] && reportMu=0.5
if ! "$bin/granularFit" "$output/results.csv" --mu "$reportMu" "${fitOptions[@]}" -o "$output/fit"; then
    # The softness constants need states reaching gammaHat ~ 0.1 in the intermediate regime;
    # without them keep the paper's and say so.
    echo "run.sh: the full fit failed (above); refitting with the paper's softness constants (--fix-softness)" >&2
    "$bin/granularFit" "$output/results.csv" --mu "$reportMu" "${fitOptions[@]}" --fix-softness -o "$output/fit"
fi
totalSeconds=$(( $(date +%s) - start ))

# The dictionary must carry every model constant (what the OpenFOAM model includes).
for entry in phiC etaS alphaQS alphaInert alphaInt I0 alpha1 beta1 gammaHat0 alpha2 beta2 exponentQS exponentInt exponentInert; do
    grep -q "^$entry  *[-0-9.e+]*;" "$output/fit/granularRheologyCoeffs" || { echo "run.sh: $entry missing from the dictionary" >&2; exit 1; }
done

/usr/bin/python3 - "$output/fit/fit.json" "$mode" "$sweepSeconds" "$totalSeconds" "$particles" "$strain" "$rates" > "$output/tableI.md" <<'PY'
import json, sys
fit = json.load(open(sys.argv[1]))
mode, sweep, total, n, strain, rates = sys.argv[2:8]
paper = {0.0: 0.636, 0.1: 0.613, 0.3: 0.596, 0.5: 0.587, 1.0: 0.581}
print("Table I from our DEM (%s mode: N = %s, strain %s, gammaHat = %s; sweep %s s, total %s s wall)\n"
      % (mode, n, strain, rates, sweep, total))
print("| mu | phiC slope crossing (used) | phiC blend fit | phiC sigma_p/p peak | paper | used - paper | within 0.003 |")
print("|---|---|---|---|---|---|---|")
for f in fit["frictions"]:
    used, blend = f["phiC"]["used"], f["phiC"]["separatrix"]
    cross = f["phiC"]["slopeCrossing"]
    peak = f["phiC"]["fluctuationPeak"]
    p = paper.get(round(f["mu"], 3))
    diff = used["value"] - p if p is not None else None
    print("| %g | %s | %.4f ± %.4f | %s | %s | %s | %s |" % (
        f["mu"], "%.4f ± %.4f" % (cross["value"], cross["standardError"]) if "value" in cross else "— (%s)" % cross["problem"],
        blend["value"], blend["standardError"],
        "%.4f ± %.4f" % (peak["value"], peak["standardError"]) if "value" in peak else "— (%s)" % peak["problem"],
        p, "%+.4f" % diff if diff is not None else "—",
        ("yes" if abs(diff) <= 0.003 else "**no**") if diff is not None else "—"))
PY
cat "$output/tableI.md"
echo "run.sh: done in $totalSeconds s; report $output/fit/report.md, dictionary $output/fit/granularRheologyCoeffs" >&2
