#!/bin/bash
# The diffusionCorrectors function object: bad entries stop the run naming
# the entry; the corrector count it sets is the one worked out by hand and
# the solver uses it. The case: the silo (2.5 mm cells, no fall region) with
# a Newtonian grain phase of nu = 10 m2/s at a fixed dt = 2e-4 s, so the
# largest diffusion number is nu dt/dx^2 = 320 on every step and the count
# is ceil(0.8 * 320^0.6) = ceil(25.48) = 26.
# Usage: diffusionCorrectors.sh <work>
. "$(dirname "$0")/caseTestFunctions.sh"
siloWithoutFallRegion "$1"
foamDictionary -entry grains -set '{ transportModel Newtonian; nu 10; rho 1500; }' \
    constant/transportProperties > /dev/null
foamDictionary -entry PIMPLE/momentumPredictor -set yes system/fvSolution > /dev/null
setEntries system/controlDict "adjustTimeStep no" "deltaT 2e-4" "endTime 0.001" "writeControl timeStep" "writeInterval 5"
meshSilo

# addCorrectors <entries>
addCorrectors()
{
    cp system/controlDict.good system/controlDict
    foamDictionary -entry functions/correctors -set \
        "{ type diffusionCorrectors; libs (\"libgranularRheologyFoam.so\"); $1 }" system/controlDict > /dev/null
}

# rejects <entries> <expected message> <what>
rejects()
{
    addCorrectors "$1"
    interFoamRejects "$2" "$3"
}
rejects "nu nu1; coefficient 0;" "coefficient = 0 is out of range: it must be > 0" "coefficient 0"
rejects "nu nu1; exponent 1.5;" "exponent = 1.5 is out of range: it must be in (0, 1]" "exponent 1.5"
rejects "nu nu1; minCorrectors 4; maxCorrectors 2;" "maxCorrectors = 2 is out of range: it must be >= minCorrectors" \
    "maxCorrectors below minCorrectors"
rejects "nu nu1; algorithm PISO;" "fvSolution has no dictionary 'PISO' (entry 'algorithm')" "a missing algorithm dictionary"
rejects "nu nuGrains;" "no viscosity field 'nuGrains' (entry 'nu')" "an unknown viscosity field"
rejects "nu nu1; shearRateFraction 1;" "shearRateFraction = 1 is out of range: it must be in [0, 1)" "shearRateFraction 1"
rejects "nu nu1; shearRateFraction -0.1;" "shearRateFraction = -0.1 is out of range: it must be in [0, 1)" \
    "shearRateFraction -0.1"
rejects "nu nu1; shearRateFraction 1e-3; U Ugrains;" "no velocity field 'Ugrains' (entry 'U')" "an unknown velocity field"

addCorrectors "nu nu1;"
interFoam > log.interFoam 2>&1 || { tail -30 log.interFoam; fail "interFoam failed"; }
/usr/bin/python3 - <<'PY'
import re, sys
log = open("log.interFoam").read()
steps = re.split(r"^Time = ", log, flags=re.M)[1:]
counts = [len(re.findall(r"Solving for p_rgh", s)) for s in steps]
expected = 26                                   # ceil(0.8 * 320**0.6), see the header
print(f"diffusionCorrectors: p_rgh solves per step {counts} (the case's own nCorrectors is 3)")
if "diffusion number 320, nCorrectors 26" not in log.replace("320.0000", "320"):
    sys.exit("FAIL: no 'diffusion number 320, nCorrectors 26' line")
if counts[0] != 3 or any(c != expected for c in counts[1:]):
    sys.exit(f"FAIL: the solver did not use {expected} correctors after the first step")
if "nCorrectors set between 26 and 26" not in log:
    sys.exit("FAIL: no summary line")
PY
echo "diffusionCorrectors: all passed"
