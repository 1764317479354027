#!/bin/bash
# The fvOption residualPhaseDrag (twoPhaseEulerFoam): the pile of
# eulerPileAtRest under air, 0.3 s with and without it. Without it the ghost
# grains (cells with alpha < 1e-6) fall through the air at their terminal
# velocity and set the solver's relative Courant number; with it they move
# with the air (relative speed < 1 % of that), the step is no longer theirs
# (fewer than half the steps), and the pile is the same (alpha within 1e-3,
# p_s at the base within 1 %). Bad entries are named with their range, and
# a solver without phase equations (interFoam) is refused.
. "$(dirname "$0")/caseTestFunctions.sh"
work=$1
options()  # options <case> <residualAlpha> <continuousVelocity>
{
    cat > "$1/system/fvOptions" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }
ghostGrains
{
    type                residualPhaseDrag;
    fields              (U.particles);
    continuousVelocity  $3;
    residualAlpha       $2;
}
DICT
}
for run in plain drag; do
    copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/eulerPile" "$work/$run"
    foamDictionary -entry endTime -set 0.3 "$work/$run/system/controlDict" > /dev/null
done
options "$work/drag" 1e-3 U.air
for run in plain drag; do
    (cd "$work/$run" && ./Allrun > log.Allrun 2>&1) || { tail -30 "$work/$run/log.twoPhaseEulerFoam"; fail "$run: the pile did not run"; }
done
grep -q "Selecting finite volume options type residualPhaseDrag" "$work/drag/log.twoPhaseEulerFoam" \
    || fail "drag: the option was not selected"

/usr/bin/python3 - "$work" <<'PY'
import os, sys
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase
work = sys.argv[1]
p = foamCase.read_parameters(os.path.join(work, "plain", "constant", "caseParameters"))
nx, ny = int(p["nx"]), int(p["ny"])
n = nx * ny
def state(run):
    case = os.path.join(work, run)
    t, path = foamCase.time_directories(case)[-1]
    field = lambda name: foamCase.read_internal_field(os.path.join(path, name), n)
    a, Up, Ua, ps = field("alpha.particles"), field("U.particles"), field("U.air"), field("ps.particles")
    ghost = max(sum((Up[i][k] - Ua[i][k]) ** 2 for k in range(3)) ** 0.5 for i in range(n) if a[i] < 1e-6)
    steps = sum(1 for line in open(os.path.join(case, "log.twoPhaseEulerFoam")) if line.startswith("Time = "))
    return t, a, ps, ghost, steps
failures = []
tp, ap, psp, ghostp, stepsp = state("plain")
td, ad, psd, ghostd, stepsd = state("drag")
print(f"t = {tp:g} s: ghost grains' speed relative to the air {ghostp:.3g} m/s without the option, {ghostd:.3g} with it; "
      f"steps {stepsp} and {stepsd}")
if abs(tp - td) > 1e-9:
    failures.append(f"the runs ended at {tp:g} and {td:g} s")
if ghostp < 0.1:
    failures.append(f"without the option the ghost grains move at only {ghostp:.3g} m/s relative to the air: nothing to test")
if ghostd >= 0.01 * ghostp:
    failures.append(f"with the option the ghost grains still move at {ghostd:.3g} m/s relative to the air")
if stepsd >= 0.5 * stepsp:
    failures.append(f"with the option {stepsd} steps, without {stepsp}: the step is still the ghost grains'")
dalpha = max(abs(x - y) for x, y in zip(ap, ad))
base = max(abs(psd[i] / psp[i] - 1) for i in range(nx // 4, 3 * nx // 4))
print(f"the pile: alpha differs by up to {dalpha:.2e}, p_s at the base (middle half) by up to {100 * base:.2f} %")
if dalpha > 1e-3:
    failures.append(f"the option changes alpha by {dalpha:.3g}")
if base > 0.01:
    failures.append(f"the option changes p_s at the base by {100 * base:.2f} %")
if failures:
    sys.exit("FAIL: " + "; ".join(failures))
print("ok: the ghost grains move with the air, the pile is unchanged")
PY

# Bad entries, each named with what it must be.
cd "$work/drag"
foamDictionary -entry endTime -set 0.301 system/controlDict > /dev/null
for value in 0 0.2; do
    options . "$value" U.air
    cp system/fvOptions system/fvOptions.good
    expectFailure twoPhaseEulerFoam system/fvOptions "residualAlpha $value" "Entry 'residualAlpha' = $value: it must be in (0, 0.1]"
done
options . 1e-3 U.particles
cp system/fvOptions system/fvOptions.good
expectFailure twoPhaseEulerFoam system/fvOptions "continuousVelocity the field itself" \
    "Entry 'continuousVelocity' = U.particles: it must be another phase's velocity than 'fields'"

# interFoam has no phase momentum equation: refused by name.
copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/pileAtRest" "$work/interFoam"
cd "$work/interFoam"
set +u
. "$WM_PROJECT_DIR/bin/tools/RunFunctions"
restore0Dir > /dev/null
runApplication blockMesh
runApplication setFields
cat > system/fvOptions <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }
ghostGrains { type residualPhaseDrag; fields (U); continuousVelocity U.air; residualAlpha 1e-3; }
DICT
cp system/fvOptions system/fvOptions.good
expectFailure interFoam system/fvOptions "interFoam" "residualPhaseDrag) acts on a phase's momentum equation (twoPhaseEulerFoam)"
