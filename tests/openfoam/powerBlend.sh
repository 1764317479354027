#!/bin/bash
# The power blend above phiC (blendExponent, an extension of the paper's law)
# selected in the model's dictionary: the shear cell with soft grains (its
# solid fraction straddles phiC) and blendExponent 3 runs, the model reports
# the form, and in every cell above phiC the solid fraction it writes is the
# inverse of pHat = (pQS^3 + pInt^3)^(1/3), computed here by hand from the
# written gammaHat and I (pHat = (gammaHat/I)^2), not the paper's additive one.
. "$(dirname "$0")/caseTestFunctions.sh"
softShearCell "$1" blendExponent 3
grep -q "pressure law above phiC: (pQS^n + pInt^n)^(1/n), blendExponent 3" log.simpleFoam \
    || fail "the model does not report blendExponent 3"
/usr/bin/python3 - <<'PY'
import os, sys
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase
t, latest = foamCase.latest_time(".")
fields = {name: foamCase.read_internal_field(os.path.join(latest, name))
          for name in ("gammaHat.nu", "I.nu", "solidFraction.nu")}
phiC, alphaQS, alphaInt, n = 0.587, 0.2, 0.099, 3.0  # Table I/II at mu = 0.5 (the case's friction)
checked = differs = 0
worst = 0.0
for g, I, phi in zip(fields["gammaHat.nu"], fields["I.nu"], fields["solidFraction.nu"]):
    if phi <= phiC + 1e-4 or g <= 0 or I <= 0:
        continue
    pHat = (g / I) ** 2
    pInt = alphaInt * g ** 0.5
    expected = phiC + ((pHat ** n - pInt ** n) ** (1 / n) / alphaQS) ** 1.5
    paper = phiC + (max(pHat - pInt, 0.0) / alphaQS) ** 1.5
    tol = 1e-3 * (expected - phiC)
    worst = max(worst, abs(phi - expected) / (expected - phiC))
    checked += 1
    differs += abs(paper - expected) > 10 * tol
if checked < 5 or worst > 1e-3 or differs < 1:
    sys.exit(f"FAIL: {checked} cells above phiC, worst relative error of phi - phiC {worst:.2e}, "
             f"{differs} where the blend makes a difference")
print(f"power blend: {checked} cells above phiC, phi - phiC within {worst:.1e} (relative) of the n = 3 inverse; "
      f"{differs} cells where it differs from the paper's: PASS")
PY
