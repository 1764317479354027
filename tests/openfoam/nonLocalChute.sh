#!/bin/bash
# The model's nonLocal option on the inclined layer of
# tests/openfoam/cases/nonLocalChute (the chute tutorial's column: interFoam,
# periodic along the slope, air above; glass beads, mu 0.5, 25 degrees, A = 1,
# t0 = 5 ms; released from the local law's steady profile). Usage:
#   nonLocalChute.sh <work> flowing   h = 10 d > h_stop = 5.41 d (the core's
#       closed form): the steady surface velocity within 3 % of the 1-D
#       reference layerFlowProfile non-local-chute (an independent finite-
#       difference solution of the same equations on 4001 nodes; 3 %: the
#       32-cell mesh, the lagged stress ratio and the free surface smeared
#       over a cell, as the chute tutorial's 3 % against the local law)
#   nonLocalChute.sh <work> robin     as flowing with a Robin base g = l_b dg/dn,
#       l_b = 1 d (the fluidity's bottom patch of type mixed, baseLength 1):
#       against the reference with --base-fluidity robin --base-length 1
#       (h_stop = xi atan(xi/l_b) = 4.44 d)
#   nonLocalChute.sh <work> dependent as flowing with the flow-dependent amplitude
#       (A = 0.3 in flow, restingAmplitude 2.5, I_A = 3e-3: h_stop = 7.4 d,
#       h_start = 13.5 d; the 1-D reference flows at 0.101 m/s, 43 % below
#       the constant A = 0.3's 0.178: a run that ignored the dependence fails),
#       within 1 % (measured +0.27 %; -2.08 % before a face's D was the mean
#       over its sides' fluidities); the start-up report's h_start is the
#       closed form at A_rest
#   nonLocalChute.sh <work> byStress  as dependent, by stress (amplitudeStress
#       0.2 Pa in place of I_A: h_stop = 7.6 d; the 1-D reference flows at
#       0.132 m/s, 26 % below the constant A's, 31 % above dependent's),
#       within 1 % on 32 cells (measured -0.05 %; +0.24 % on 64, +0.23 % on
#       128; a face D that was the mean of its two sides' D gave the wall at
#       g = 0 the resting length over half a cell: -3.4 % on 32 cells)
#   nonLocalChute.sh <work> stopping  h = 4 d < h_stop: the layer stops,
#       max |U| over the grains < 1e-3 m/s at t = 2 s (from the local law's
#       0.055 m/s), and still flows at t = 0.05 s (it stops by the
#       fluidity's decay)
#   nonLocalChute.sh <work> local     amplitude 0, and the option absent: each
#       within 3 % of the local law's surface velocity (layerFlowProfile
#       chute; the chute tutorial's tolerance), and the two velocity fields
#       within 0.5 % of each other (A = 0 has the local law's steady states;
#       measured 0.30 %: its stress ratio from the face tractions, the local
#       model's nu from the cell's shear rate)
#   nonLocalChute.sh <work> restart   continued from t = 0.5 with
#       initialFluidity local: the written fluidity is read (a restart), the
#       first step changes it by < 1 %
# Every run: fluidity >= 0 in every cell.
. "$(dirname "$0")/caseTestFunctions.sh"
work=$1 mode=$2

runCase()  # runCase <folder> <checkProfile arguments>...
(
    cd "$1"; shift
    ./Allrun.pre > log.Allrun.pre 2>&1 || { cat log.Allrun.pre; fail "Allrun.pre"; }
    interFoam > log.interFoam 2>&1 || { tail -30 log.interFoam; fail "interFoam stopped"; }
    grep -q "ChialvoSunSundaresan: warning" log.interFoam && { grep "warning" log.interFoam; fail "set-up warning"; }
    ./checkProfile "$@"
)

case "$mode" in
flowing)
    copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/nonLocalChute" "$work"
    runCase "$work" --expect flowing --tolerance 0.03
    # The report at the last write time: the stress ratio tan(25 deg) =
    # 0.46631 of the steady layer, L = h - dz = 9.6875 mm (the loaded cells'
    # centres), xi = A d/sqrt(0.46631 - 0.382) = 3.444 mm: L/xi = 2.813, matters.
    line=$(grep "non-local at t = 2:" "$work/log.interFoam" | tail -1)
    [ -n "$line" ] || fail "no L/xi line at t = 2 in the log"
    echo "$line"
    /usr/bin/python3 - "$line" <<'PY' || fail "L/xi report"
import re, sys
line = sys.argv[1]
ratio = float(re.search(r"L/xi = (\S+)", line).group(1))
mu = float(re.search(r"mean stress ratio (\S+);", line).group(1))
ok = abs(mu - 0.46631) < 0.005 and abs(ratio - 2.813) < 0.05 and "the non-local term matters" in line
print(f"report: mu {mu:.4f} (0.4663 +- 0.005), L/xi {ratio:.3f} (2.813 +- 0.05): {'PASS' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
PY
    ;;
robin)
    copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/nonLocalChute" "$work"
    foamDictionary -entry baseLength -set 1 "$work/constant/caseParameters" > /dev/null
    foamDictionary -entry boundaryField/bottom -set "{ type mixed; refValue uniform 0; refGradient uniform 0; valueFraction uniform 1; value uniform 0; }" \
        "$work/0.orig/fluidity.nu1" > /dev/null
    runCase "$work" --expect flowing --tolerance 0.03
    grep -q "1 mixed (Robin) patches g = l_b dg/dn, l_b 0.001 m" "$work/log.interFoam" || fail "the Robin patch not reported"
    ;;
dependent)
    copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/nonLocalChute" "$work"
    setEntries "$work/constant/caseParameters" "amplitude 0.3" "restingAmplitude 2.5" "amplitudeInertialNumber 3e-3"
    # the branch relaxes more slowly than the constant-A layer: run to 5 s
    foamDictionary -entry endTime -set 5 "$work/system/controlDict" > /dev/null
    runCase "$work" --expect flowing --tolerance 0.01
    grep -q "A_rest 2.5 at rest (I_A 0.003)" "$work/log.interFoam" || fail "the flow-dependent amplitude not reported"
    # The start-up report's rest state: h_start is the closed form at A_rest
    # (layerFlowProfile stopping --amplitude 2.5) at the report's stress ratio.
    report=$(grep -A1 "non-local at t = 5:" "$work/log.interFoam" | tail -2 | tr '\n' ' ')
    echo "$report"
    mu=$(echo "$report" | sed -n 's/.*mean stress ratio \([-0-9.e+]*\) in fast flow.*/\1/p')
    hStart=$(echo "$report" | sed -n 's/.*h_start = \([-0-9.e+]*\) m.*/\1/p')
    [ -n "$mu" ] && [ -n "$hStart" ] || fail "no rest state (h_start) in the start-up report at t = 5"
    param() { foamDictionary -entry "$1" -value "$work/constant/caseParameters"; }
    ratio=$(/usr/bin/python3 -c "import math; print(repr($mu / math.tan(math.radians($(param angle)))))")
    expected=$(layerFlowProfile --d "$(param d)" --rhoS "$(param rhoS)" --k "$(param k)" --mu "$(param mu)" \
                   --normal-stress-ratio "$ratio" stopping --amplitude "$(param restingAmplitude)" --angle "$(param angle)" \
               | awk -F, '$1 ~ /^[0-9]/ && NF == 2 && !done { print $2; done = 1 }')
    /usr/bin/python3 -c "
import sys
h, e = $hStart, $expected
ok = abs(h / e - 1) < 1e-6
print(f'report h_start {h:.6g} m against layerFlowProfile stopping at A_rest {e:.6g} m: {\"PASS\" if ok else \"FAIL\"}')
sys.exit(0 if ok else 1)" || fail "h_start of the report"
    ;;
byStress)
    copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/nonLocalChute" "$work"
    setEntries "$work/constant/caseParameters" "amplitude 0.3" "restingAmplitude 2.5" "amplitudeStress 0.2"
    foamDictionary -entry endTime -set 5 "$work/system/controlDict" > /dev/null
    runCase "$work" --expect flowing --tolerance 0.01
    grep -q "A_rest 2.5 at rest (by stress: exp(-I_g p/sigma_A), sigma_A 0.2 Pa)" "$work/log.interFoam" \
        || fail "the amplitude by stress not reported"
    ;;
stopping)
    copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/nonLocalChute" "$work"
    setEntries "$work/constant/caseParameters" "height 0.004" "airHeight 0.001" "nCells 16" "nAirCells 4"
    foamDictionary -entry writeInterval -set 0.05 "$work/system/controlDict" > /dev/null
    runCase "$work" --expect stopped
    # It stops by the fluidity's decay, not because g started at 0 (then nu =
    # nuMax and the layer would stop within h^2/nuMax = 2e-6 s): at t = 0.05 s
    # (10 t0) the grains still flow and g is still of the local law's order.
    /usr/bin/python3 - "$work" <<'PY' || fail "the layer did not flow before it stopped"
import os, sys
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase
t, first = foamCase.time_directories(sys.argv[1])[1]
alpha = foamCase.read_internal_field(os.path.join(first, "alpha.grains"))
U = foamCase.read_internal_field(os.path.join(first, "U"), len(alpha))
g = foamCase.read_internal_field(os.path.join(first, "fluidity.nu1"), len(alpha))
u = max(abs(v[0]) for v, a in zip(U, alpha) if a > 0.5)
gMax = max(x for x, a in zip(g, alpha) if a > 0.5)
ok = u > 5e-3 and gMax > 1
print(f"at t = {t:g}: max u over the grains {u:.3g} m/s (> 5e-3), max g {gMax:.3g} 1/s (> 1): {'PASS' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
PY
    ;;
local)
    for variant in zeroAmplitude absent; do
        copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/nonLocalChute" "$work/$variant"
        tp="$work/$variant/constant/transportProperties"
        if [ $variant = zeroAmplitude ]; then
            foamDictionary -entry amplitude -set 0 "$work/$variant/constant/caseParameters" > /dev/null
        else
            foamDictionary -entry grains/ChialvoSunSundaresanCoeffs/nonLocal -remove "$tp" > /dev/null
        fi
        echo "$variant:"
        runCase "$work/$variant" --expect local --tolerance 0.03
    done
    /usr/bin/python3 - "$work" <<'PY' || fail "amplitude 0 against the option absent"
import os, sys
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase
work = sys.argv[1]
(t0, a), (t1, b) = (foamCase.latest_time(os.path.join(work, v)) for v in ("zeroAmplitude", "absent"))
alpha = foamCase.read_internal_field(os.path.join(b, "alpha.grains"))
ua, ub = (foamCase.read_internal_field(os.path.join(d, "U"), len(alpha)) for d in (a, b))
grains = [i for i, x in enumerate(alpha) if x > 0.5]
diff = max(abs(ua[i][0] - ub[i][0]) for i in grains) / max(abs(ub[i][0]) for i in grains)
ok = t0 == t1 and diff <= 5e-3
print(f"amplitude 0 against the option absent at t = {t1:g}: max |dU_x| over the grains {100 * diff:.3f} % "
      f"of max U_x: {'PASS' if ok else 'FAIL'} (0.5 %)")
sys.exit(0 if ok else 1)
PY
    ;;
restart)
    # A restart (startFrom latestTime) with initialFluidity local continues
    # from the written fluidity instead of taking the local model's again: the
    # first step after t = 0.5 changes g by far less than the local model's g
    # differs from it (a factor ~2-3 in this flowing layer).
    copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/nonLocalChute" "$work"
    (
        cd "$work"
        foamDictionary -entry endTime -set 0.5 system/controlDict > /dev/null
        ./Allrun.pre > log.Allrun.pre 2>&1 || { cat log.Allrun.pre; fail "Allrun.pre"; }
        interFoam > log.interFoam.1 2>&1 || { tail -30 log.interFoam.1; fail "interFoam stopped"; }
        setEntries system/controlDict "startFrom latestTime" "endTime 0.5001" "writeInterval 1e-4" "adjustTimeStep no" \
            "deltaT 1e-4"
        interFoam > log.interFoam.2 2>&1 || { tail -30 log.interFoam.2; fail "interFoam stopped on restart"; }
        grep -q "is a written state (non-uniform): continued from it" log.interFoam.2 \
            || fail "the restart did not report continuing from the written fluidity"
    )
    /usr/bin/python3 - "$work" <<'PY' || fail "the restart's fluidity"
import os, sys
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase
work = sys.argv[1]
alpha = foamCase.read_internal_field(os.path.join(work, "0.5", "alpha.grains"))
g0, g1 = (foamCase.read_internal_field(os.path.join(work, t, "fluidity.nu1"), len(alpha)) for t in ("0.5", "0.5001"))
grains = [i for i, a in enumerate(alpha) if a > 0.5]
change = max(abs(g1[i] - g0[i]) for i in grains) / max(g0[i] for i in grains)
ok = change < 1e-2
print(f"restart at t = 0.5: the first step changes g by {100 * change:.3g} % of max g over the grains: "
      f"{'PASS' if ok else 'FAIL'} (< 1 %)")
sys.exit(0 if ok else 1)
PY
    ;;
*)
    fail "unknown mode '$mode' (flowing, robin, stopping, local, restart)"
    ;;
esac
echo "nonLocalChute $mode: all passed"
