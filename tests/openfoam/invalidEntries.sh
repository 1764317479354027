#!/bin/bash
# Bad or missing coefficients must stop the solver with a FatalIOError that
# names the entry, the file and the allowed range.
. "$(dirname "$0")/caseTestFunctions.sh"
copyCase "$GRANULAR_PROJECT_DIR/tutorials/shearCell" "$1"
cd "$1"
cp -r 0.orig 0
blockMesh > log.blockMesh 2>&1

coeffs=constant/transportProperties
cp "$coeffs" "$coeffs.good"

# expectError <description> <pattern>...: simpleFoam must fail and print every pattern
expectError() { expectFailure simpleFoam "$coeffs" "$@"; }

foamDictionary -entry ChialvoSunSundaresanCoeffs/mu -set 1.5 "$coeffs" > /dev/null
expectError "mu outside the table" "Entry 'mu' = 1.5" "\[0, 1\]" "transportProperties"

foamDictionary -entry ChialvoSunSundaresanCoeffs/d -set -1e-3 "$coeffs" > /dev/null
expectError "negative diameter" "Entry 'd' = -0.001" "(0, inf)" "transportProperties"

foamDictionary -entry ChialvoSunSundaresanCoeffs/nuMax -remove "$coeffs" > /dev/null
expectError "missing nuMax" "Missing entry 'nuMax'" "transportProperties"

foamDictionary -entry ChialvoSunSundaresanCoeffs/nuMin -set 20 "$coeffs" > /dev/null
expectError "nuMin above nuMax" "Entry 'nuMax' = 10" "(nuMin, inf)"

foamDictionary -entry ChialvoSunSundaresanCoeffs/mu -remove "$coeffs" > /dev/null
expectError "neither mu nor constants" "Missing entry 'phiC'" "friction coefficient 'mu'"

foamDictionary -entry ChialvoSunSundaresanCoeffs/I0 -set 0 "$coeffs" > /dev/null
expectError "zero I0" "Entry 'I0' = 0" "(0, inf)"

foamDictionary -entry ChialvoSunSundaresanCoeffs/blendExponent -add 0 "$coeffs" > /dev/null
expectError "blend exponent of 0" "Entry 'blendExponent' = 0" "(0, inf)"

foamDictionary -entry ChialvoSunSundaresanCoeffs/denseBlend -add 1.5 "$coeffs" > /dev/null
expectError "dense blend above 1" "Entry 'denseBlend' = 1.5" "\[0, 1\]"

foamDictionary -entry ChialvoSunSundaresanCoeffs/denseBlend -add 1 "$coeffs" > /dev/null
foamDictionary -entry ChialvoSunSundaresanCoeffs/blendExponent -add 2 "$coeffs" > /dev/null
expectError "dense blend with a power blend" "Entry 'denseBlend' = 1" "0 when blendExponent != 1"

foamDictionary -entry ChialvoSunSundaresanCoeffs/regularisation -set wellposed "$coeffs" > /dev/null
expectError "unknown form of the law" "Entry 'regularisation' = wellposed" "wellPosed (the default) and paper"

foamDictionary -entry ChialvoSunSundaresanCoeffs/pressureRelaxation -set 0 "$coeffs" > /dev/null
expectError "pressure relaxation of 0" "Entry 'pressureRelaxation' = 0" "(0, 1\]"

foamDictionary -entry ChialvoSunSundaresanCoeffs/pMin -add -1 "$coeffs" > /dev/null
expectError "negative pressure floor" "Entry 'pMin' = -1" "\[0, inf)" "transportProperties"

foamDictionary -entry ChialvoSunSundaresanCoeffs/normalStressRatio -add 2.5 "$coeffs" > /dev/null
expectError "normal-stress ratio above 2" "Entry 'normalStressRatio' = 2.5" "(0.5, 2\]" "transportProperties"

# A law whose hard part has no well-posed joint (etaS = 0: a power law at low I).
foamDictionary -entry ChialvoSunSundaresanCoeffs/etaS -set 0 "$coeffs" > /dev/null
expectError "no well-posed joint" "Entry 'etaS' = 0" "inside its well-posed"

# The non-local option (nonLocal sub-dictionary): each entry named with its range.
nonLocal="ChialvoSunSundaresanCoeffs/nonLocal"
setNonLocal() { foamDictionary -entry "$nonLocal" -set "{ $1 }" "$coeffs" > /dev/null; }
setNonLocal "amplitude 20; timeScale 5e-3;"
expectError "non-local amplitude above 10" "Entry 'amplitude' = 20" "\[0, 10\]" "transportProperties"
setNonLocal "amplitude -0.5; timeScale 5e-3;"
expectError "negative non-local amplitude" "Entry 'amplitude' = -0.5" "\[0, 10\]"
setNonLocal "amplitude 0.5; timeScale 0;"
expectError "fluidity time scale of 0" "Entry 'timeScale' = 0" "(0, inf)" "transportProperties"
setNonLocal "amplitude 0.5; timeScale 5e-3; baseLength -1;"
expectError "negative base length" "Entry 'baseLength' = -1" "\[0, inf)"
setNonLocal "timeScale 5e-3;"
expectError "missing amplitude" "Missing entry 'amplitude'" "non-local amplitude"
setNonLocal "amplitude 0.5;"
expectError "missing time scale" "Missing entry 'timeScale'" "fluidity time scale"
setNonLocal "amplitude 0.5; timeScale 5e-3; amplitud 1;"
expectError "unknown entry in nonLocal" "Unknown entry 'amplitud' in nonLocal" "baseLength"
setNonLocal "amplitude 0.5; timeScale 5e-3; initialFluidity file;"
expectError "unknown initial fluidity" "Entry 'initialFluidity' = file" "local" "read"
foamDictionary -entry "$nonLocal" -set "on" "$coeffs" > /dev/null
expectError "nonLocal not a dictionary" "Entry 'nonLocal' must be a sub-dictionary"

# A fitted set given explicitly runs (one SIMPLE iteration is enough to know).
foamDictionary -entry ChialvoSunSundaresanCoeffs/phiC -set 0.59 "$coeffs" > /dev/null
foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
simpleFoam > log.simpleFoam 2>&1 || { cat log.simpleFoam; fail "explicit phiC override did not run"; }
grep -q "phiC 0.59" log.simpleFoam || fail "override of phiC not reported"
echo "invalidEntries: all passed"
