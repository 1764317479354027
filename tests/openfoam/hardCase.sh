#!/bin/bash
# The hard cases of the stability suite (issue 11), each in a copy and judged
# by a check that can fail. Usage: hardCase.sh <work folder> <case> [nonLocal|nonLocalByStress]
# (nonLocalByStress: as nonLocal with the DEM-calibrated amplitude by stress,
# A = 0.0935, restingAmplitude 3.68, amplitudeStress 0.0159 Pa (validation/nonLocal/calibration.json, rounded), for glass of
# d = 1 mm; nonLocal: with the model's nonLocal option, A = 1.23, t0 = 5 ms,
# initialFluidity local, rough walls fixedValue 0 for the fluidity, free
# surfaces zeroGradient; the fluidity must also stay finite and >= 0, and a
# collapse's deposit lie on the floor (no floor cell behind the front below
# alpha 0.5); for pileAtRest, columnCollapse, columnCollapsePredictorOn,
# chuteFromRest and chuteFromRestStopping)
#   shearCellInterFoam  the shear cell from rest in interFoam, momentum
#                       predictor on (tutorials/shearCell/interFoam): within 2 %
#                       of U_top of the law's profile, steady
#   chuteFromRestSoft   the chute tutorial (from rest, nuMax = 10, predictor
#                       on) with soft grains (k = 1e3 N/m, gammaHat ~ 1e-3,
#                       where the softness term matters): within 3 % of the
#                       Bagnold profile's surface velocity
#   pileAtRest          the pile under air for 1 s with the predictor on:
#                       |U| < 1e-3 m/s in the grains, fields finite, nu
#                       bounded, volume kept, no set-up warning (nonLocal:
#                       with diffusionCorrectors, shearRateFraction 1e-3, too)
#   columnCollapse      a column of aspect ratio 2 released until it stops
#                       (predictor off; nonLocal: until 0.9 s): runout and
#                       height within the published scaling band
#   columnCollapsePredictorOn  the same with the predictor on and the pressure
#                       correctors set by diffusionCorrectors (coefficient 0.35)
#   columnCollapseLargeCap  the column at nuMax = 1e2 with the predictor on
#                       and the set-up that stops it there (capForm harmonic,
#                       pressureRelaxation 1, pMin 1 Pa, fluxVelocity, p_rgh
#                       relTol 0, 0.9 s): the published band, stopped, and the
#                       runout within 2 % of the same column (nuMax = 1e2)
#                       with the predictor off as shipped
#   chuteFromRest       (nonLocal only) the layer of tests/openfoam/cases/nonLocalChute
#                       (h = 10 d > h_stop = 5.41 d at its A = 1, 25 degrees,
#                       predictor on with fluxVelocity) released from rest
#                       (initialFluidity local: g = p/(rho nuMax) at the start):
#                       its steady surface velocity within 3 % of the 1-D
#                       reference layerFlowProfile non-local-chute at 2 s
#   chuteFromRestStopping  (nonLocal only) the same layer at h = 4 d < h_stop
#                       from rest: max |U| over the grains < 1e-3 m/s at 2 s
#   siloPredictorOn     the silo tutorial (nuMax = 10) with the predictor on
#                       and the pressure correctors set by diffusionCorrectors
#                       (defaults): rate steady within 5 % over 0.2-0.4 s and
#                       within 5 % of the same silo with the predictor off;
#                       and the same with shearRateFraction 1e-3: also right,
#                       with fewer pressure solves than with the defaults
. "$(dirname "$0")/caseTestFunctions.sh"
work=$1
name=$2
option=${3:-}
case "$option" in
    ''|nonLocal) ;;
    nonLocalByStress)
        export NONLOCAL_AMPLITUDE=0.0935 NONLOCAL_EXTRA="restingAmplitude 3.68; amplitudeStress 0.0159;" ;;
    *) fail "unknown option '$option' (nonLocal, nonLocalByStress)" ;;
esac
nonLocal() { [ -n "$option" ]; }
project=$GRANULAR_PROJECT_DIR
steps() { echo "$name: $(grep -c '^Time = ' "$1") time steps"; }
# The column collapse (in its case folder) with the nonLocal option: rough floor
# and far wall, free atmosphere; 0.9 s, as the non-local deposit comes to rest
# later than the local one (below 1e-3 of the peak kinetic energy from 0.58 s on,
# local 0.49 s); the local model's nu in the cells with alpha < 0.3, else the air
# next to the front sits at nuMax and is trapped under the deposit (predictor off:
# 4 of 69 floor cells below alpha 0.5, on: 6 of 67; validation/nonLocal/columnCollapse).
nonLocalCollapse()
{
    nonLocalOption "floor fixedValue" "symmetry symmetryPlane" "farWall fixedValue" \
        "atmosphere zeroGradient" "frontAndBack empty"
    foamDictionary -entry endTime -set 0.9 system/controlDict > /dev/null
    foamDictionary -entry grains/ChialvoSunSundaresanCoeffs/nonLocal/materialFraction -set 0.3 \
        constant/transportProperties > /dev/null
}

case "$name" in
shearCellInterFoam)
    copyCase "$project/tutorials/shearCell" "$work"
    cd "$work/interFoam"
    ./Allrun
    steps log.interFoam
    noSetUpWarnings log.interFoam  # the tutorial's interFoam variant, as shipped
    ;;
chuteFromRestSoft)
    copyCase "$project/tutorials/chute" "$work"
    cd "$work"
    foamDictionary -entry k -set 1e3 constant/caseParameters > /dev/null
    ./Allrun
    steps log.interFoam
    ;;
pileAtRest)
    copyCase "$project/tests/openfoam/cases/pileAtRest" "$work"
    cd "$work"
    nonLocal && nonLocalOption "walls fixedValue" "frontAndBack empty"
    foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
    foamDictionary -entry writeInterval -set 0.5 system/controlDict > /dev/null
    foamDictionary -entry PIMPLE/momentumPredictor -set yes system/fvSolution > /dev/null
    if nonLocal; then
        # With fluxVelocity alone the option blows up here (7 m/s within 1 s; the
        # model warns): diffusionCorrectors as well (predictor off also runs:
        # validation/nonLocal/predictorOn).
        foamDictionary -entry functions -set "{ correctors { type diffusionCorrectors; \
            libs (\"libgranularRheologyFoam.so\"); nu nu1; shearRateFraction 1e-3; } }" system/controlDict > /dev/null
    fi
    ./Allrun
    steps log.interFoam
    noSetUpWarnings log.interFoam
    postProcess -func writeCellVolumes -latestTime > log.cellVolumes 2>&1
    "$project/tests/openfoam/checkFields" --nu-max 10 --max-speed 1e-3 --speed-in-grains
    ;;
columnCollapse)
    copyCase "$project/tests/openfoam/cases/columnCollapse" "$work"
    cd "$work"
    nonLocal && nonLocalCollapse
    ./Allrun
    steps log.interFoam
    ;;
columnCollapsePredictorOn)
    # With 3 correctors the predictor leaves the deposit creeping (E_k spikes of
    # 4e-3 of the peak); the corrector count, 3 to 68 here, stops it.
    copyCase "$project/tests/openfoam/cases/columnCollapse" "$work"
    cd "$work"
    predictorOnWithCorrectors "coefficient 0.35;"
    nonLocal && nonLocalCollapse
    ./Allrun
    steps log.interFoam
    ;;
columnCollapseLargeCap)
    # The hard cap keeps twitching there (not stopped by 0.9 s at 10 and 30) and the
    # relaxed law's pressure (0.2) lets the start burst (E_k 0.44-0.80 E_p(0) at 0.03 s)
    # (validation/stability/record.md, Robustness, item 8).
    for mode in off on; do
        copyCase "$project/tests/openfoam/cases/columnCollapse" "$work/$mode"
        (
            cd "$work/$mode"
            foamDictionary -entry nuMax -set 100 constant/caseParameters > /dev/null
            foamDictionary -entry endTime -set 0.9 system/controlDict > /dev/null
            if [ $mode = on ]; then
                coeffs=grains/ChialvoSunSundaresanCoeffs
                for entry in "capForm harmonic" "pressureRelaxation 1" "pMin 1"; do
                    foamDictionary -entry "$coeffs/${entry% *}" -add "${entry#* }" constant/transportProperties > /dev/null
                done
                foamDictionary -entry PIMPLE/momentumPredictor -set yes system/fvSolution > /dev/null
                foamDictionary -entry solvers/p_rgh/relTol -set 0 system/fvSolution > /dev/null
                [ -f system/fvOptions ] || echo 'FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }' > system/fvOptions
                echo 'fluxVelocity { type fluxVelocity; fields (U); }' >> system/fvOptions
            fi
            ./Allrun > log.Allrun 2>&1 || { cat log.Allrun; fail "column collapse, predictor $mode, nuMax 1e2"; }
            tail -1 log.Allrun
            steps log.interFoam
            grep -o "runout (L_inf - L0)/L0 = [0-9.e+-]*" log.Allrun | grep -o "[0-9.e+-]*$" > ../runout-$mode.txt
        )
    done
    /usr/bin/python3 - "$work" <<'PY'
import sys
off, on = (float(open(f"{sys.argv[1]}/runout-{m}.txt").read()) for m in ("off", "on"))
change = (on - off) / off
print(f"columnCollapseLargeCap: runout {on:.4g} (predictor on) against {off:.4g} (off): {100 * change:+.2f} %: "
      f"{'PASS' if abs(change) <= 0.02 else 'FAIL'} (within 2 %)")
sys.exit(0 if abs(change) <= 0.02 else 1)
PY
    ;;
chuteFromRest|chuteFromRestStopping)
    nonLocal || fail "$name: with the nonLocal option only (hardCase.sh <work> $name nonLocal)"
    copyCase "$project/tests/openfoam/cases/nonLocalChute" "$work"
    cd "$work"
    expect=flowing
    if [ $name = chuteFromRestStopping ]; then
        expect=stopped
        setEntries constant/caseParameters "height 0.004" "airHeight 0.001" "nCells 16" "nAirCells 4"
    fi
    ./Allrun.pre > log.Allrun.pre 2>&1 || { cat log.Allrun.pre; fail "Allrun.pre"; }
    cp 0.orig/U 0/U  # from rest, not from initialProfile's local steady profile
    interFoam > log.interFoam 2>&1 || { tail -30 log.interFoam; fail "interFoam stopped"; }
    steps log.interFoam
    ./checkProfile --expect $expect --tolerance 0.03
    ;;
siloPredictorOn)
    # With 3 correctors the predictor blows up here (diffusion numbers up to
    # ~1600 in the static grains); diffusionCorrectors sets 3 to 67.
    rm -f "$work/rates.txt"  # one line per mode below, appended by checkFlowRate
    for mode in off on onShearRate; do
        copyCase "$project/tutorials/silo" "$work/$mode"
        (
            cd "$work/$mode"
            foamDictionary -entry endTime -set 0.41 system/controlDict > /dev/null
            [ $mode = on ] && predictorOnWithCorrectors ""
            [ $mode = onShearRate ] && predictorOnWithCorrectors "shearRateFraction 1e-3;"
            ./Allrun --window 0.2 0.4 --table ../rates.txt
            steps log.interFoam
        )
    done
    /usr/bin/python3 - "$work" <<'PY'
import re, sys
work = sys.argv[1]
(_, _, W_off, _), (_, _, W_on, _), (_, _, W_rate, _) = [map(float, l.split()) for l in open(work + "/rates.txt")]
solves = {mode: open(f"{work}/{mode}/log.interFoam").read().count("Solving for p_rgh") for mode in ("on", "onShearRate")}
ok = True
for label, W in (("defaults", W_on), ("shearRateFraction 1e-3", W_rate)):
    change = (W - W_off) / W_off
    ok &= abs(change) <= 0.05
    print(f"siloPredictorOn ({label}): W = {W:.4g} (predictor on) against {W_off:.4g} kg/(m s) (off): "
          f"{100 * change:+.2f} %: {'PASS' if abs(change) <= 0.05 else 'FAIL'} (within 5 %)")
fewer = solves["onShearRate"] < solves["on"]
ok &= fewer
print(f"siloPredictorOn: {solves['onShearRate']} pressure solves with shearRateFraction 1e-3 against {solves['on']} "
      f"with the defaults: {'PASS' if fewer else 'FAIL'} (fewer)")
sys.exit(0 if ok else 1)
PY
    ;;
*)
    fail "unknown hard case '$name'"
    ;;
esac
if nonLocal; then
    cd "$work"
    checkFluidityBounded
    case "$name" in columnCollapse*) checkDepositOnFloor ;; esac
fi
