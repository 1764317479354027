#!/bin/bash
# The whole chain, DEM -> sweep -> fit -> dictionary -> OpenFOAM case: the
# quick phiC validation (granularShear states through granularSweep, fitted by
# granularFit) writes granularRheologyCoeffs; the shear cell includes it in
# place of 'mu' and runs; the model reports the fitted constants.
. "$(dirname "$0")/caseTestFunctions.sh"
work=$1
rm -rf "$work" && mkdir -p "$work"
"$GRANULAR_PROJECT_DIR/validation/phiC/run.sh" --quick --output "$work/phiC" > "$work/phiC.log" 2>&1 \
    || { tail -30 "$work/phiC.log"; fail "quick sweep and fit failed"; }
coeffs="$work/phiC/fit/granularRheologyCoeffs"
[ -f "$coeffs" ] || fail "no $coeffs"

copyCase "$GRANULAR_PROJECT_DIR/tutorials/shearCell" "$work/case"
cd "$work/case"
cp "$coeffs" constant/
sed -i 's|^    mu          \$mu;|    #include "granularRheologyCoeffs"|' constant/transportProperties
grep -q '#include "granularRheologyCoeffs"' constant/transportProperties || fail "could not include the coefficients"
foamDictionary -entry endTime -set 20 system/controlDict > /dev/null
cp -r 0.orig 0
blockMesh > log.blockMesh 2>&1
simpleFoam > log.simpleFoam 2>&1 || { tail -30 log.simpleFoam; fail "simpleFoam with the fitted coefficients failed"; }

# The constants the model reports are the fitted ones (to the printed precision).
/usr/bin/python3 - "$coeffs" log.simpleFoam <<'PY'
import re, sys
coeffs = {m.group(1): float(m.group(2)) for m in
          (re.match(r"\s*(\w+)\s+([-+0-9.eE]+)\s*;", line) for line in open(sys.argv[1])) if m}
log = open(sys.argv[2]).read()
for name in ("phiC", "etaS", "alphaQS", "alphaInert", "alphaInt"):
    m = re.search(rf"\b{name} ([-+0-9.eE]+)", log)
    if not m or abs(float(m.group(1)) - coeffs[name]) > 1e-5 * abs(coeffs[name]):
        sys.exit(f"FAIL: {name} reported {m.group(1) if m else 'nothing'}, fitted {coeffs[name]}")
print("fittedCoefficients: the shear cell ran with the fitted constants "
      + ", ".join(f"{n} {coeffs[n]:.4g}" for n in ("phiC", "etaS", "alphaQS")) + ": PASS")
PY
