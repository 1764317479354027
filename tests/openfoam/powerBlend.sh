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
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tests", "openfoam"))
from solidFractionCheck import ALPHA_INT, ALPHA_QS, PHI_C, check
n = 3.0
check(lambda pHat, g: PHI_C + ((pHat ** n - (ALPHA_INT * g ** 0.5) ** n) ** (1 / n) / ALPHA_QS) ** 1.5,
      "power blend (n = 3 inverse)")
PY
