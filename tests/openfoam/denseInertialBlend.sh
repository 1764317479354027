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
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tests", "openfoam"))
from solidFractionCheck import ALPHA_INT, ALPHA_QS, PHI_C, check
alphaDense = 100.0


def law(phi, g):
    q = ALPHA_QS * (phi - PHI_C) ** (2.0 / 3.0)
    u, v = ALPHA_INT * g ** 0.5, alphaDense * g * g
    return q + (u * u + q * v) / (u + q)


def bisected(pHat, g):
    lo, hi = PHI_C, 0.74
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if law(mid, g) < pHat else (lo, mid)
    return 0.5 * (lo + hi)


check(bisected, "dense inertial blend (bisected inverse)")
PY
