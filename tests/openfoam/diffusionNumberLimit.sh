#!/bin/bash
# The diffusionNumberLimit function object: bad entries stop the run naming
# the entry; the time step it sets is the one worked out by hand from the
# case (uniform cells dx, static grains at nu = nuMax: dt = D dx^2 / nuMax).
# Usage: diffusionNumberLimit.sh <work>
. "$(dirname "$0")/caseTestFunctions.sh"
copyCase "$GRANULAR_PROJECT_DIR/tutorials/silo" "$1"
cd "$1"
set +u  # RunFunctions expects unset variables to be empty
. "$WM_PROJECT_DIR/bin/tools/RunFunctions"
foamDictionary -entry fallHeight -set 0 constant/caseParameters > /dev/null  # no baffles: quicker
foamDictionary -entry nuMax -set 1 constant/caseParameters > /dev/null
foamDictionary -entry endTime -set 0.002 system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 0.002 system/controlDict > /dev/null
./Allrun.pre > /dev/null
runApplication setFields
cp system/controlDict system/controlDict.good

# addLimit <nu field> <maxDiffusionNumber>
addLimit()
{
    cp system/controlDict.good system/controlDict
    foamDictionary -entry functions/diffusionLimit -set \
        "{ type diffusionNumberLimit; libs (\"libgranularRheologyFoam.so\"); nu $1; maxDiffusionNumber $2; }" \
        system/controlDict > /dev/null
}

addLimit nu1 -1
if interFoam > log.bad 2>&1; then fail "maxDiffusionNumber -1 accepted"; fi
grep -q "maxDiffusionNumber = -1 is out of range: it must be > 0" log.bad || { cat log.bad; fail "bad limit: no named error"; }
echo "ok: maxDiffusionNumber -1 rejected by name"

addLimit nuGrains 4
if interFoam > log.bad 2>&1; then fail "unknown field nuGrains accepted"; fi
grep -q "no viscosity field 'nuGrains' (entry 'nu')" log.bad || { cat log.bad; fail "unknown field: no named error"; }
echo "ok: an unknown viscosity field rejected by name"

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
