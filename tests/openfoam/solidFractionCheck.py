"""Shared by the case tests of the pressure law's forms (powerBlend.sh,
denseInertialBlend.sh): the solid fraction the model wrote above phiC
against the inverse of the form under test, worked out by the test itself
from the written gammaHat and I (pHat = (gammaHat/I)^2)."""
import os
import sys

sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase  # noqa: E402

# Table I/II at mu = 0.5, the shear cell's friction.
PHI_C, ALPHA_QS, ALPHA_INT = 0.587, 0.2, 0.099


def check(expected_phi, label):
    """expected_phi(pHat, gammaHat): the form's phi. Exits with FAIL unless
    at least 5 cells lie above phiC, every written phi - phiC is within 1e-3
    (relative) of the expected one, and the form differs from the paper's
    additive inverse in at least one cell."""
    _, latest = foamCase.latest_time(".")
    fields = {name: foamCase.read_internal_field(os.path.join(latest, name))
              for name in ("gammaHat.nu", "I.nu", "solidFraction.nu")}
    checked = differs = 0
    worst = 0.0
    for g, I, phi in zip(fields["gammaHat.nu"], fields["I.nu"], fields["solidFraction.nu"]):
        if phi <= PHI_C + 1e-4 or g <= 0 or I <= 0:
            continue
        pHat = (g / I) ** 2
        expected = expected_phi(pHat, g)
        paper = PHI_C + (max(pHat - ALPHA_INT * g ** 0.5, 0.0) / ALPHA_QS) ** 1.5
        tol = 1e-3 * (expected - PHI_C)
        worst = max(worst, abs(phi - expected) / (expected - PHI_C))
        checked += 1
        differs += abs(paper - expected) > 10 * tol
    if checked < 5 or worst > 1e-3 or differs < 1:
        sys.exit(f"FAIL: {checked} cells above phiC, worst relative error of phi - phiC {worst:.2e}, "
                 f"{differs} where the blend makes a difference")
    print(f"{label}: {checked} cells above phiC, phi - phiC within {worst:.1e} (relative) of the "
          f"expected inverse; {differs} cells where it differs from the paper's: PASS")
