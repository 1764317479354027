#!/bin/bash
# The plug channel (tests/openfoam/cases/plugChannel): a plane channel driven
# by a uniform body force at a uniform confining pressure, with a central plug
# (tau/p < etaS), in interFoam with the momentum predictor on.
# 1. The recommended set-up for the predictor on (the case's: the fluxVelocity
#    fvOption, p_rgh relTol 0) at nuMax 1 on 80 and 160 cells against the law
#    capped at 1 m2/s (layerFlowProfile channel --nu-max 1): the error falls
#    with the mesh, the finer mesh is within 3 % of the law's centre speed,
#    and the model prints no set-up warning.
# 2. The model's defaults alone (no fluxVelocity, p_rgh relTol 0.01): run to
#    0.2 s the centre speed is 1.3 m/s against the law's 0.17
#    (validation/stability/setUpWarnings); the model must say so at the first
#    step, once.
# 3. The same set-up changed during the run (fvSolution re-read): switching
#    the predictor off with fluxVelocity still on prints that warning, once,
#    and nothing before.
. "$(dirname "$0")/caseTestFunctions.sh"
work=$1
case=$GRANULAR_PROJECT_DIR/tests/openfoam/cases/plugChannel
warning="ChialvoSunSundaresan: warning:"

# 1. Two meshes with the recipe
for cells in 80 160; do
    copyCase "$case" "$work/recipe$cells"
    (
        cd "$work/recipe$cells"
        foamDictionary -entry nCells -set $cells constant/caseParameters > /dev/null
        foamDictionary -entry nuMax -set 1 constant/caseParameters > /dev/null
        ./Allrun --tolerance 1 > log.Allrun 2>&1 || { cat log.Allrun; fail "recipe, $cells cells: the run failed"; }
        grep "^plugChannel:" log.Allrun
        echo "plugChannel: $(grep -c '^Time = ' log.interFoam) time steps"
        noSetUpWarnings log.interFoam
    )
done
/usr/bin/python3 - "$work" <<'PY'
import re, sys
errors = {}
for cells in (80, 160):
    log = open(f"{sys.argv[1]}/recipe{cells}/log.Allrun").read()
    errors[cells] = float(re.search(r"nuMax = 1 m2/s \(hard\): max \|u - u_capped\|/u_law\(centre\) = (\S+) %", log).group(1))
falls, within = errors[160] < errors[80], errors[160] <= 3
print(f"plugChannel: against layerFlowProfile channel --nu-max 1: {errors[80]:.3f} % on 80 cells, {errors[160]:.3f} % "
      f"on 160: {'PASS' if falls and within else 'FAIL'} (falls with the mesh: {falls}; within 3 %: {within})")
sys.exit(0 if falls and within else 1)
PY

# 2. The defaults without fluxVelocity: the warning at the first step, once
copyCase "$case" "$work/defaults"
cd "$work/defaults"
sed -i '/^fluxVelocity/,/^}/d' system/fvOptions
! grep -q "type *fluxVelocity" system/fvOptions || fail "fluxVelocity still in system/fvOptions"
foamDictionary -entry solvers/p_rgh/relTol -set 0.01 system/fvSolution > /dev/null
foamDictionary -entry endTime -set 1e-4 system/controlDict > /dev/null  # about 6 steps
set +u  # RunFunctions expects unset variables to be empty
. "$WM_PROJECT_DIR/bin/tools/RunFunctions"
restore0Dir > /dev/null
runApplication blockMesh
runApplication interFoam
n=$(grep -c "^$warning momentumPredictor on without the fluxVelocity fvOption" log.interFoam || true)
[ "$n" = 1 ] || { grep "$warning" log.interFoam; fail "defaults: the fluxVelocity warning printed $n times, not once"; }
first=$(grep -n "^Time = " log.interFoam | head -2 | tail -1 | cut -d: -f1)
at=$(grep -n "^$warning" log.interFoam | cut -d: -f1)
[ "$at" -lt "$first" ] || fail "defaults: the warning came after the first time step"
grep "^$warning" log.interFoam
echo "ok: the defaults without fluxVelocity are warned about at the first step, once"

# 3. A change during the run: the predictor switched off (fluxVelocity on)
copyCase "$case" "$work/runTime"
cd "$work/runTime"
foamDictionary -entry nCells -set 80 constant/caseParameters > /dev/null
foamDictionary -entry runTimeModifiable -set yes system/controlDict > /dev/null
foamDictionary -entry endTime -set 0.5 system/controlDict > /dev/null  # about 1000 steps
foamDictionary -entry OptimisationSwitches -set "{ fileModificationSkew 0; }" system/controlDict > /dev/null
restore0Dir > /dev/null
runApplication blockMesh
interFoam > log.interFoam 2>&1 &
solver=$!
for i in $(seq 600); do  # until 50 steps have run (at most a minute)
    [ "$(grep -c '^Time = ' log.interFoam)" -ge 50 ] && break
    kill -0 $solver 2> /dev/null || break
    sleep 0.1
done
stepsBefore=$(grep -c '^Time = ' log.interFoam)
# edited beside and renamed over: interFoam must never re-read a half-written file
cp system/fvSolution system/fvSolution.edit
foamDictionary -entry PIMPLE/momentumPredictor -set no system/fvSolution.edit > /dev/null
mv system/fvSolution.edit system/fvSolution
wait $solver || { tail -20 log.interFoam; fail "runTime: interFoam failed"; }
[ "$stepsBefore" -ge 50 ] || fail "runTime: only $stepsBefore steps before the change"
n=$(grep -c "^$warning" log.interFoam || true)
m=$(grep -c "^$warning the fluxVelocity fvOption with momentumPredictor off" log.interFoam || true)
[ "$n" = 1 ] && [ "$m" = 1 ] || { grep "$warning" log.interFoam; fail "runTime: $n warnings ($m on the change), not one"; }
at=$(grep -n "^$warning" log.interFoam | cut -d: -f1)
before=$(head -n "$at" log.interFoam | grep -c '^Time = ')
[ "$before" -ge "$stepsBefore" ] || fail "runTime: the warning came at step $before, before the change at step $stepsBefore"
echo "ok: the predictor switched off at step $stepsBefore is warned about at step $before, once ($(grep -c '^Time = ' log.interFoam) steps)"
echo "plugChannel: all passed"
