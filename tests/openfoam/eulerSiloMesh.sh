#!/bin/bash
# The particle-phase model (twoPhaseEulerFoam): a small silo (20 d wide, an
# orifice of 8 d, filled 40 d high) against its own finer run: W on cells of
# d/2 within 15 % of W on cells of d (the averaging window while the fill is
# still high), both positive and steady within 20 % between the window's
# quarters. Measured: 2.240 and 2.463 kg/(m s), +10.0 % (the
# orifice holds 8 cells on the coarse mesh; the DEM's W at 7.5 and 9 d
# brackets 2.6): a band that catches a broken model, not a convergence proof.
# And the coarse silo on 2 ranks drains as on one: W within 3 % (round-off
# differences between the ranks grow in the static zones beside the orifice,
# by ~45 % per step, so the runs agree in their rates, not cell by cell;
# parallelMatchesSerial.twoPhaseEulerFoam/silo compares the first 20 steps).
# And with the orifice's cells halved (orificeRefinement 1, box 0.5 D) it drains
# between the coarse and the fine mesh's rates, within 3 %: measured 2.470
# (the orifice zone's orientation on a refined mesh: it summed to 0 when half
# its faces had their owner below the floor).
. "$(dirname "$0")/caseTestFunctions.sh"
small()  # small <folder> <dx> [parallel|refined]
{
    copyCase "$GRANULAR_PROJECT_DIR/tutorials/twoPhaseEulerFoam/silo" "$1"
    (cd "$1"
     params=constant/caseParameters
     # the start at the discharge's step: a comparison of meshes at one protocol (the
     # tutorial's smaller start step would double the fine run's cost)
     setEntries $params "orifice 0.008" "width 0.02" "fill 0.04" "height 0.045" "fallHeight 0.01" "dx $2" \
         "startUpMaxCo 0.2"
     foamDictionary -entry endTime -set 0.27 system/controlDict > /dev/null
     [ "${3:-}" = refined ] && foamDictionary -entry orificeRefinement -set 1 $params > /dev/null
     if [ "${3:-}" = parallel ]; then
         set +u
         . "$WM_PROJECT_DIR/bin/tools/RunFunctions"
         ./Allrun.pre > /dev/null
         runApplication decomposePar
         mpirun --allow-run-as-root --oversubscribe -np 2 twoPhaseEulerFoam -parallel > log.twoPhaseEulerFoam 2>&1 \
             || { tail -20 log.twoPhaseEulerFoam; fail "the parallel silo failed"; }
         ./checkFlowRate --window 0.1 0.25 --tolerance 1e9 --max-spread 0.2 > log.Allrun 2>&1 \
             || { tail -5 log.Allrun; fail "the silo on 2 ranks did not drain steadily"; }
     else
         ./Allrun --window 0.1 0.25 --tolerance 1e9 --max-spread 0.2 > log.Allrun 2>&1 \
             || { tail -5 log.Allrun; fail "the silo at dx = $2 did not run or drain steadily"; }
     fi
     grep "silo (Euler-Euler)" log.Allrun)
}
small "$1/coarse" 0.001
small "$1/fine" 0.0005
small "$1/parallel" 0.001 parallel
small "$1/refined" 0.001 refined
W() { sed -n 's/.*W = \([-0-9.e+]*\) kg.*/\1/p' "$1/log.Allrun"; }
coarse=$(W "$1/coarse"); fine=$(W "$1/fine"); parallel=$(W "$1/parallel"); refined=$(W "$1/refined")
echo "W on cells of d: $coarse kg/(m s), of d/2: $fine kg/(m s)"
awk -v c="$coarse" -v f="$fine" 'BEGIN { exit !(c > 0 && f > 0 && (c / f - 1 < 0.15) && (f / c - 1 < 0.15)) }' \
    || fail "the discharge rate changes by more than 15 % with the mesh"
echo "ok: the small silo's discharge rate is within 15 % on both meshes"
echo "W on 2 ranks: $parallel kg/(m s)"
awk -v c="$coarse" -v p="$parallel" 'BEGIN { exit !(p > 0 && (c / p - 1 < 0.03) && (p / c - 1 < 0.03)) }' \
    || fail "the silo on 2 ranks drains at another rate than on one"
echo "ok: on 2 ranks the small silo drains at the serial rate within 3 %"
echo "W with the orifice's cells halved (orificeRefinement 1): $refined kg/(m s)"
awk -v c="$coarse" -v f="$fine" -v r="$refined" 'BEGIN { lo = c < f ? c : f; hi = c < f ? f : c
    exit !(r > 0 && r >= 0.97 * lo && r <= 1.03 * hi) }' \
    || fail "the silo with orificeRefinement 1 drains outside the coarse and fine meshes' rates (within 3 %)"
echo "ok: with orificeRefinement 1 the small silo drains between the coarse and the fine mesh's rates (within 3 %)"
