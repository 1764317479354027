#!/bin/bash
# A finite mass released on a rough slope (tests/openfoam/cases/slopeDeposit:
# interFoam, 2-D, a block of 20 d x 10 d at rest at 23 degrees, the paper's
# constants at mu = 0.5, soft grains K = 2e5, r = 1.051, A = 1.231, t0 = 5 ms,
# predictor off). Above the law's yield angle (r tan 23 = 0.446 > mu_s) the
# local law has no stopping height, so:
#   nonLocal: the mass comes to rest (max |U| over the grains < 1e-3 m/s at
#       t = 3 s) and leaves a deposit no thicker than the non-local law's
#       h_stop(23 deg) (the core's closed form, layerFlowProfile stopping): a
#       layer thicker than h_stop flows on;
#   local (the option removed): still moving at 3 s (> 1e-3 m/s), or run off
#       to an end wall.
# Measured: it stops by 3 s (5.6e-6 m/s), 4.49 d thick against h_stop 7.64 d;
# the local law's mass is still moving at 2.4 mm/s and has reached the end
# wall. (Before the fluidity moved with the grains and stopped at the free
# surface, the larger deposit of validation/nonLocal/deposit still flowed at
# 8 mm/s at 3.5 s.)
. "$(dirname "$0")/caseTestFunctions.sh"
work=$1
for mode in nonLocal local; do
    copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/slopeDeposit" "$work/$mode"
    if [ $mode = local ]; then
        foamDictionary -entry grains/ChialvoSunSundaresanCoeffs/nonLocal -remove \
            "$work/$mode/constant/transportProperties" > /dev/null
        rm "$work/$mode/0.orig/fluidity.nu1"
    fi
done
param() { foamDictionary -entry "$1" -value "$work/nonLocal/constant/caseParameters"; }
hStop=$(layerFlowProfile --k "$(param k)" --mu "$(param mu)" --normal-stress-ratio "$(param normalStressRatio)" \
            stopping --amplitude "$(param amplitude)" --angle "$(param angle)" \
        | awk -F, -v d="$(param d)" '$1 ~ /^[0-9]/ && NF == 2 && !done { print $2/d; done = 1 }')
[ -n "$hStop" ] || fail "no h_stop from layerFlowProfile stopping"
echo "the non-local law's h_stop at $(param angle) degrees: $hStop d"
(cd "$work/nonLocal" && ./Allrun --no-plot > log.Allrun 2>&1) || { tail -5 "$work/nonLocal/log.Allrun"; fail "nonLocal: the deposit"; }
cat "$work/nonLocal/log.checkDeposit"
/usr/bin/python3 - "$work/nonLocal/deposit.json" "$hStop" <<'PY' || fail "nonLocal: the deposit's thickness"
import json, sys
r, h_stop = json.load(open(sys.argv[1])), float(sys.argv[2])
thick = r["thickness_middle_third"] / 1e-3
ok = thick <= h_stop and not r["at_wall"]
print(f"nonLocal deposit thickness {thick:.3f} d <= h_stop {h_stop:.3f} d: {'PASS' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
PY
(cd "$work/local" && ./Allrun --no-plot > log.Allrun 2>&1) && fail "local: the mass stopped (the local law has no h_stop above its yield angle)"
grep -q "slopeDeposit:" "$work/local/log.checkDeposit" || { tail -5 "$work/local/log.Allrun"; fail "local: the run"; }
echo "local: $(cat "$work/local/log.checkDeposit"): PASS (it does not stop)"
echo "nonLocalDeposit: all passed"
