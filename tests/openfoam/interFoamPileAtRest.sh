#!/bin/bash
# The model as the granular phase of interFoam (p looked up after the mixture
# is built): a pile at rest under air, gamma-dot = 0 nearly everywhere, p <= 0
# in the air, grains/air viscosity ratio up to 1e9. Fields stay finite, nu
# bounded, the grains' volume conserved to 1e-6 and the pile at rest.
. "$(dirname "$0")/caseTestFunctions.sh"
copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/pileAtRest" "$1"
cd "$1"
./Allrun
grep -q "ChialvoSunSundaresan granular rheology for nu1" log.interFoam || fail "model not selected"
postProcess -func writeCellVolumes -latestTime > log.cellVolumes 2>&1
"$GRANULAR_PROJECT_DIR/tests/openfoam/checkFields" --nu-max 10 --max-speed 1e-3
