#!/bin/bash
# The particle-phase model (twoPhaseEulerFoam): bad or missing entries stop
# the solver with an error that names the entry and the allowed range, and a
# set-up known to fail (the particle-pressure coefficient without the secant
# interpolation) stops it with the recipe; glass beads run with the particle
# pressure of k/d = 3e6 Pa (pressureStiffnessMax) and no warning, without the
# bound they get a warning; the good dictionary none.
. "$(dirname "$0")/caseTestFunctions.sh"
copyCase "$GRANULAR_PROJECT_DIR/tutorials/twoPhaseEulerFoam/shearCell" "$1"
cd "$1"
set +u
. "$WM_PROJECT_DIR/bin/tools/RunFunctions"
restore0Dir > /dev/null
runApplication blockMesh
runApplication setFields
foamDictionary -entry endTime -set 1e-3 system/controlDict > /dev/null

model=constant/turbulenceProperties.particles
cat > "$model" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties.particles; }
simulationType RAS;
RAS
{
    RASModel ChialvoSunSundaresan;
    turbulence on;
    printCoeffs on;
    ChialvoSunSundaresanCoeffs { d 1e-3; rhoS 2500; k 2568.2; mu 0.5; nuMax 10; }
}
DICT
cp "$model" "$model.good"

# expectError <description> <pattern>...: the solver must stop and print every pattern
expectError() { expectFailure twoPhaseEulerFoam "$model" "$@"; }
set() { foamDictionary -entry "RAS/ChialvoSunSundaresanCoeffs/$1" -set "$2" "$model" > /dev/null; }
remove() { foamDictionary -entry "RAS/ChialvoSunSundaresanCoeffs/$1" -remove "$model" > /dev/null; }

# The good dictionary runs (a reference for the failures below).
twoPhaseEulerFoam > log.good 2>&1 || { tail -30 log.good; fail "the good dictionary did not run"; }
echo "ok: the good dictionary runs"
noSetUpWarnings log.good
set k 7e7
twoPhaseEulerFoam > log.stiff 2>&1 || { tail -30 log.stiff; fail "glass beads (k 7e7) did not run"; }
noSetUpWarnings log.stiff
grep -q "the particle pressure's grains: k = 3000 N/m (k/d bounded by pressureStiffnessMax = 3000000 Pa" log.stiff \
    || { grep -i "pressure's grains" log.stiff; fail "glass beads (k 7e7): the pressure's k not bounded to 3e6 d"; }
echo "ok: glass beads run with the particle pressure of k/d = 3e6 Pa, no warning"
set pressureStiffnessMax 0
twoPhaseEulerFoam > log.stiff 2>&1 || true
grep -q "ChialvoSunSundaresan: warning: the particle pressure's k/d = 7e+10 Pa is stiffer than" log.stiff \
    || { grep -i warning log.stiff; fail "glass beads (k 7e7) without the bound: no warning about the stiffness"; }
echo "ok: glass beads without the bound warned about"
cp "$model.good" "$model"

set mu 1.5;            expectError "mu outside the table" "Entry 'mu' = 1.5" "\[0, 1\]" "turbulenceProperties.particles"
set k -1;              expectError "negative stiffness" "Entry 'k' = -1" "(0, inf)"
remove nuMax;          expectError "missing nuMax" "Missing entry 'nuMax'"
set phiDilute 0.7;     expectError "phiDilute above phiC" "Entry 'phiDilute' = 0.7" "(0, phiC)"
set pPrimeMax -1;      expectError "negative pPrimeMax" "Entry 'pPrimeMax' = -1" "\[0, inf)"
set pressureStiffnessMax -1; expectError "negative pressureStiffnessMax" "Entry 'pressureStiffnessMax' = -1" "\[0, inf)"
set rateStrain 0;      expectError "rateStrain of 0" "Entry 'rateStrain' = 0" "(0, 10\]"
set normalStressRatio 3; expectError "normalStressRatio above 2" "Entry 'normalStressRatio' = 3" "(0.5, 2\]"
set regularisation wellposed; expectError "unknown form of the law" "Entry 'regularisation' = wellposed" "wellPosed (the default) and paper"
set nuMaxx 10;         expectError "a misspelt entry" "Unknown entry 'nuMaxx'" "the entries of"
set rhoS 2600;         expectError "rhoS not the phase's density" "Entry 'rhoS' = 2600" "differs from the density of phase particles"
set d 2e-3;            expectError "d not the phase's diameter" "Entry 'd' = 0.002" "differs from the diameter of phase particles"

# Without the secant interpolation of the particle-pressure coefficient the
# model stops at the end of the first step with the fvSchemes line to add.
cp system/fvSchemes system/fvSchemes.good
foamDictionary -entry interpolationSchemes -set "{ default linear; }" system/fvSchemes > /dev/null
expectError "pPrime not interpolated with particlePressureSecant" "not interpolated with the secant scheme" "particlePressureSecant particles"
cp system/fvSchemes.good system/fvSchemes

# The silo tutorial's runSolver (its start at a smaller step) names a bad start
# entry and its range before it runs anything.
copyCase "$GRANULAR_PROJECT_DIR/tutorials/twoPhaseEulerFoam/silo" "$1/silo"
cd "$1/silo"
params=constant/caseParameters
cp $params $params.good
foamDictionary -entry startUpMaxCo -set 0 $params > /dev/null
expectFailure ./runSolver $params "startUpMaxCo of 0" "startUpMaxCo = 0" "(0, 1\]"
foamDictionary -entry startUpTime -set 1 $params > /dev/null
expectFailure ./runSolver $params "startUpTime after endTime" "startUpTime = 1" "(0, 0.37\]"
cmp -s system/controlDict "$GRANULAR_PROJECT_DIR/tutorials/twoPhaseEulerFoam/silo/system/controlDict" \
    || fail "runSolver left system/controlDict changed"
# Its Allrun.pre names a bad refinement of the orifice before it meshes.
foamDictionary -entry orificeRefinement -set 4 $params > /dev/null
expectFailure ./Allrun.pre $params "orificeRefinement of 4" "orificeRefinement = 4" "0, 1, 2, 3"
foamDictionary -entry orificeRefinementSize -set -1 $params > /dev/null
expectFailure ./Allrun.pre $params "orificeRefinementSize below 0" "orificeRefinementSize = -1" "\[0, 10\]"
