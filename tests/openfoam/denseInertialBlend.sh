#!/bin/bash
# The dense inertial blend above phiC (denseBlend, alphaDense: an extension of
# the paper's law) selected in the model's dictionary: the shear cell with
# soft grains (its solid fraction straddles phiC) runs with denseBlend 1 and
# alphaDense 100, the model reports the form, and in every cell above phiC
# the solid fraction it writes is the inverse of
# pHat = pQS + (pInt^2 + pQS pDense)/(pInt + pQS), pDense = alphaDense gammaHat^2,
# found here by bisection from the written gammaHat and I (pHat = (gammaHat/I)^2),
# not the model's closed form, and not the paper's additive law.
. "$(dirname "$0")/caseTestFunctions.sh"
softShearCell "$1" denseBlend 1 alphaDense 100
grep -q "pressure law above phiC: pQS + (pInt^2 + w pQS pDense)/(pInt + w pQS), pDense = alphaDense gammaHat^2, denseBlend w 1, alphaDense 100" \
    log.simpleFoam || fail "the model does not report the dense inertial blend"
/usr/bin/python3 - <<'PY'
import os, sys
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase
t, latest = foamCase.latest_time(".")
fields = {name: foamCase.read_internal_field(os.path.join(latest, name))
          for name in ("gammaHat.nu", "I.nu", "solidFraction.nu")}
phiC, alphaQS, alphaInt, alphaDense = 0.587, 0.2, 0.099, 100.0  # Table I/II at mu = 0.5 (the case's friction)

def law(phi, g):
    q = alphaQS * (phi - phiC) ** (2.0 / 3.0)
    u, v = alphaInt * g ** 0.5, alphaDense * g * g
    return q + (u * u + q * v) / (u + q)

checked = differs = 0
worst = 0.0
for g, I, phi in zip(fields["gammaHat.nu"], fields["I.nu"], fields["solidFraction.nu"]):
    if phi <= phiC + 1e-4 or g <= 0 or I <= 0:
        continue
    pHat = (g / I) ** 2
    lo, hi = phiC, 0.74
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if law(mid, g) < pHat else (lo, mid)
    expected = 0.5 * (lo + hi)
    paper = phiC + (max(pHat - alphaInt * g ** 0.5, 0.0) / alphaQS) ** 1.5
    tol = 1e-3 * (expected - phiC)
    worst = max(worst, abs(phi - expected) / (expected - phiC))
    checked += 1
    differs += abs(paper - expected) > 10 * tol
if checked < 5 or worst > 1e-3 or differs < 1:
    sys.exit(f"FAIL: {checked} cells above phiC, worst relative error of phi - phiC {worst:.2e}, "
             f"{differs} where the blend makes a difference")
print(f"dense inertial blend: {checked} cells above phiC, phi - phiC within {worst:.1e} (relative) of the "
      f"bisected inverse; {differs} cells where it differs from the paper's: PASS")
PY
