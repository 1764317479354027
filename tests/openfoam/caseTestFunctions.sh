# Shared by the OpenFOAM case tests: set up the environment and copy a case
# into the test's own work folder (argument 1), leaving the source tree clean.
set -euo pipefail
. "$GRANULAR_PROJECT_DIR/etc/bashrc"

# copyCase <case folder> <work folder>
copyCase()
{
    rm -rf "$2"
    mkdir -p "$(dirname "$2")"
    cp -r "$1" "$2"
    (cd "$2" && ./Allclean > /dev/null)
}

fail()
{
    echo "FAIL: $*" >&2
    exit 1
}

# setEntries <dictionary file> "entry value"...: foamDictionary -set of each
setEntries()
{
    local file=$1 entry
    shift
    for entry in "$@"; do
        foamDictionary -entry "${entry% *}" -set "${entry#* }" "$file" > /dev/null
    done
}

# The silo tutorial without its fall region (no baffles: quicker), for the
# function-object tests: siloWithoutFallRegion <work> copies it there and
# enters it; after the test's own settings, meshSilo meshes and fills it and
# keeps the controlDict as system/controlDict.good.
siloWithoutFallRegion()
{
    copyCase "$GRANULAR_PROJECT_DIR/tutorials/silo" "$1"
    cd "$1"
    set +u  # RunFunctions expects unset variables to be empty
    . "$WM_PROJECT_DIR/bin/tools/RunFunctions"
    foamDictionary -entry fallHeight -set 0 constant/caseParameters > /dev/null
}

meshSilo()
{
    ./Allrun.pre > /dev/null
    runApplication setFields
    cp system/controlDict system/controlDict.good
}

# predictorOnWithCorrectors "<entries>": the case in the current folder with
# the momentum predictor on and the pressure correctors set by
# diffusionCorrectors (nu1, the grains' viscosity, and the entries given).
predictorOnWithCorrectors()
{
    foamDictionary -entry PIMPLE/momentumPredictor -set yes system/fvSolution > /dev/null
    foamDictionary -entry functions/correctors -set \
        "{ type diffusionCorrectors; libs (\"libgranularRheologyFoam.so\"); nu nu1; $1 }" \
        system/controlDict > /dev/null
}

# interFoamRejects <expected message> <what>: interFoam on the case in the
# current folder must stop with the message (an entry named with its range).
interFoamRejects()
{
    if interFoam > log.bad 2>&1; then fail "$2 accepted"; fi
    grep -qF "$1" log.bad || { tail -20 log.bad; fail "$2: no named error"; }
    echo "ok: $2 rejected by name"
}

# The shear cell with soft grains (k = 1e3 N/m: its solid fraction straddles
# phiC), for the tests of the pressure law's forms: softShearCell <work>
# <entry> <value> ... copies it there, enters it, adds each entry to
# ChialvoSunSundaresanCoeffs and runs 200 SIMPLE iterations (log.simpleFoam).
softShearCell()
{
    copyCase "$GRANULAR_PROJECT_DIR/tutorials/shearCell" "$1"
    cd "$1"
    shift
    foamDictionary -entry k -set 1e3 constant/caseParameters > /dev/null
    while [ $# -gt 1 ]; do
        foamDictionary -entry "ChialvoSunSundaresanCoeffs/$1" -add "$2" constant/transportProperties > /dev/null
        shift 2
    done
    foamDictionary -entry endTime -set 200 system/controlDict > /dev/null
    foamDictionary -entry writeInterval -set 200 system/controlDict > /dev/null
    set +u  # RunFunctions expects unset variables to be empty
    . "$WM_PROJECT_DIR/bin/tools/RunFunctions"
    restore0Dir > /dev/null
    runApplication blockMesh
    runApplication simpleFoam
}

# noSetUpWarnings <log>...: the model printed no set-up warning (it prints one
# line "ChialvoSunSundaresan: warning: ..." for each set-up known to fail).
noSetUpWarnings()
{
    if grep -h "ChialvoSunSundaresan: warning:" "$@"; then
        fail "set-up warnings in $*"
    fi
    echo "ok: no set-up warning in $*"
}

# expectFailure <solver> <dictionary> <description> <pattern>...: the solver
# must stop and print every pattern (log.bad); then the dictionary is restored
# from <dictionary>.good.
expectFailure()
{
    local solver=$1 dictionary=$2 what=$3; shift 3
    if "$solver" > log.bad 2>&1; then
        fail "$what: $solver did not stop"
    fi
    for pattern in "$@"; do
        grep -q -- "$pattern" log.bad || { tail -30 log.bad; fail "$what: no '$pattern' in the error"; }
    done
    echo "ok: $what"
    cp "$dictionary.good" "$dictionary"
}

# nonLocalOption "<patch> <type>" ...: the case in the current folder (interFoam,
# phase grains) with the model's nonLocal option (A = 1.23, the DEM's h_stop
# calibration of validation/nonLocal; t0 = 5 ms; initialFluidity local), the
# fluidity's boundary conditions (0.orig/fluidity.nu1: fixedValue 0 for a rough
# wall, zeroGradient for a free surface or the atmosphere, the mesh's own types
# for empty, symmetryPlane and cyclic patches) and a PBiCGStab solver for it (asymmetric: the fluidity is transported).
nonLocalOption()
{
    {
        echo 'FoamFile { version 2.0; format ascii; class volScalarField; object fluidity.nu1; }'
        echo 'dimensions [0 0 -1 0 0 0 0];'
        echo 'internalField uniform 0;'
        echo 'boundaryField {'
        for bc in "$@"; do
            case ${bc#* } in
                fixedValue) echo "    ${bc% *} { type fixedValue; value uniform 0; }" ;;
                *)          echo "    ${bc% *} { type ${bc#* }; }" ;;
            esac
        done
        echo '}'
    } > 0.orig/fluidity.nu1
    foamDictionary -entry grains/ChialvoSunSundaresanCoeffs/nonLocal -set \
        "{ amplitude ${NONLOCAL_AMPLITUDE:-1.23}; timeScale 5e-3; initialFluidity local; ${NONLOCAL_EXTRA:-} }" \
        constant/transportProperties > /dev/null
    /usr/bin/python3 - <<'PY'
import re
text = open("system/fvSolution").read()
if "fluidity" not in text:
    text, n = re.subn(r"^solvers\s*\{", lambda m: m.group(0) + '\n    "fluidity.*" { solver PBiCGStab; preconditioner DILU; '
                      'tolerance 1e-12; relTol 0; }', text, count=1, flags=re.M)
    assert n == 1, "system/fvSolution: no solvers dictionary"
open("system/fvSolution", "w").write(text)
PY
}

# The fluidity's least and largest values over the cells at the latest time
# (nonLocal option): fails if any is below 0 or not finite.
checkFluidityBounded()
{
    /usr/bin/python3 - <<'PY' || fail "fluidity not bounded"
import math, os, sys
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase
t, d = foamCase.latest_time(".")
g = foamCase.read_internal_field(os.path.join(d, "fluidity.nu1"))
ok = all(math.isfinite(x) for x in g) and min(g) >= 0
print(f"fluidity at t = {t:g}: min {min(g):.4g}, max {max(g):.4g} 1/s: {'PASS' if ok else 'FAIL'} (finite, >= 0)")
sys.exit(0 if ok else 1)
PY
}

# The deposit lies on the floor (column collapse, in the case folder): every cell
# of the floor row behind the front (the last floor cell at alpha > 0.5) at
# alpha >= 0.5, no air under the grains (the local model's deposit: min 0.67).
checkDepositOnFloor()
{
    /usr/bin/python3 - <<'PY' || fail "air under the deposit"
import os, sys
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase
t, d = foamCase.latest_time(".")
alpha = foamCase.read_internal_field(os.path.join(d, "alpha.grains"))
C = foamCase.read_internal_field(os.path.join(d, "C"), len(alpha))
yFloor = min(c[1] for c in C)
row = sorted((c[0], a) for c, a in zip(C, alpha) if abs(c[1] - yFloor) < 1e-9)
front = max(i for i, (x, a) in enumerate(row) if a > 0.5)
low = [a for x, a in row[:front] if a < 0.5]
ok = not low
print(f"deposit on the floor at t = {t:g}: {len(low)} of the {front} floor cells behind the front below alpha 0.5"
      f" (least {min(a for x, a in row[:front + 1]):.3g}): {'PASS' if ok else 'FAIL'} (none)")
sys.exit(0 if ok else 1)
PY
}
