#!/bin/bash
# The diffusionNumberLimit function object: bad entries stop the run naming
# the entry; the time step it sets is the one worked out by hand from the
# case (uniform cells dx, static grains at nu = nuMax: dt = D dx^2 / nuMax).
# Usage: diffusionNumberLimit.sh <work>
. "$(dirname "$0")/caseTestFunctions.sh"
siloWithoutFallRegion "$1"
foamDictionary -entry nuMax -set 1 constant/caseParameters > /dev/null
foamDictionary -entry endTime -set 0.002 system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 0.002 system/controlDict > /dev/null
meshSilo

# addLimit <nu field> <maxDiffusionNumber>
addLimit()
{
    cp system/controlDict.good system/controlDict
    foamDictionary -entry functions/diffusionLimit -set \
        "{ type diffusionNumberLimit; libs (\"libgranularRheologyFoam.so\"); nu $1; maxDiffusionNumber $2; }" \
        system/controlDict > /dev/null
}

addLimit nu1 -1
interFoamRejects "maxDiffusionNumber = -1 is out of range: it must be > 0" "maxDiffusionNumber -1"
addLimit nuGrains 4
interFoamRejects "no viscosity field 'nuGrains' (entry 'nu')" "an unknown viscosity field"

addLimit nu1 4
interFoam > log.interFoam 2>&1 || { tail -30 log.interFoam; fail "interFoam failed"; }
/usr/bin/python3 - <<'PY'
import re, sys
log = open("log.interFoam").read()
dts = [float(x) for x in re.findall(r"^deltaT = (\S+)", log, re.M)]
dx, nu_max, D = 0.0025, 1.0, 4.0           # the case: dx 2.5 mm, nuMax 1, limit 4
expected = D * dx * dx / nu_max            # 2.5e-5 s
# The first steps come before the limit binds: nu grows to nuMax in the static
# grains as the law's relaxed pressure builds up (pressureRelaxation 0.2).
later = dts[5:]
worst = max(later) / expected
bound = sum(abs(dt / expected - 1) < 1e-9 for dt in later)
print(f"diffusionNumberLimit: {len(dts)} steps, largest dt {max(later):.6g} s, expected limit {expected:.6g} s, "
      f"{bound} steps at the limit")
if worst > 1 + 1e-9 or bound < len(later) // 2:
    sys.exit("FAIL: the time step is not the diffusion limit")
if "time steps shortened to diffusion number 4" not in log:
    sys.exit("FAIL: no summary line")
PY
echo "diffusionNumberLimit: all passed"
