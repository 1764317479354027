#!/usr/bin/python3
"""How the dense branch's rate dependence parts from the law (issue 13).

Above phiC the law is p = blend(pQS, pInt), pQS = alphaQS (phi - phiC)^(2/3),
pInt = alphaInt gammaHat^b with b = 1/2 (the paper's), blended as the sum
(n = 1) or as (pQS^n + pInt^n)^(1/n). This fits the dense side alone
(training states with phi >= phiC + 0.002, overlap <= 0.07; phiC fixed at the
per-mu fit's value) in ln pHat with four forms: the paper's (A), the power
blend (B), the power blend with b free (C), the sum with b free (D), and
predicts the held-out states above phiC. A diagnosis of the form, not a fit
the model uses: the dilute side and eta are left out.

Usage: denseExponent.py TRAINING.csv HELDOUT.csv MU PHIC
"""
import csv
import math
import statistics
import sys

import numpy as np
from scipy.optimize import least_squares


def states(path, mu, phic):
    out = []
    with open(path) as f:
        for r in csv.DictReader(f):
            if abs(float(r["mu"]) - mu) > 1e-9 or float(r["overlap"]) > 0.07:
                continue
            phi, g, p = float(r["phi"]), float(r["gammaHat"]), float(r["pHat"])
            if phi >= phic + 0.002:
                out.append((phi, g, p))
    return out


def model(x, phi, g, phic, form):
    aqs, aint = math.exp(x[0]), math.exp(x[1])
    n = math.exp(x[2]) if form in ("B", "C") else 1.0
    b = x[3] if form in ("C", "D") else 0.5
    qs = aqs * (phi - phic) ** (2.0 / 3.0)
    it = aint * g ** b
    return (qs ** n + it ** n) ** (1.0 / n)


def main():
    training, heldout, mu, phic = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    tr, ho = states(training, mu, phic), states(heldout, mu, phic)
    print(f"mu = {mu:g}, phiC = {phic:g}: {len(tr)} training and {len(ho)} held-out states with "
          f"phi >= phiC + 0.002\n")
    print("| form | alphaQS | alphaInt | n | b | s.d. ln p (training) | held-out: median / median abs. / "
          "max abs. error (within 15 %) | held-out gammaHat <= 1e-2 |")
    print("|---|---|---|---|---|---|---|---|")
    for form, label in (("A", "paper: sum, b = 1/2"), ("B", "power blend, b = 1/2"),
                        ("C", "power blend, b free"), ("D", "sum, b free")):
        x0 = [math.log(0.2), math.log(0.08), math.log(1.4), 0.5]
        res = least_squares(lambda x: [math.log(model(x, phi, g, phic, form) / p) for phi, g, p in tr], x0)
        x = res.x
        sd = float(np.std(res.fun))
        err = [(model(x, phi, g, phic, form) / p - 1.0, g) for phi, g, p in ho]

        def summary(e):
            if not e:
                return "-"
            return (f"{100 * statistics.median(e):+.0f} / {100 * statistics.median(map(abs, e)):.0f} / "
                    f"{100 * max(map(abs, e)):.0f} % ({sum(abs(v) <= 0.15 for v in e)}/{len(e)})")
        n = math.exp(x[2]) if form in ("B", "C") else 1.0
        b = x[3] if form in ("C", "D") else 0.5
        print(f"| {form}: {label} | {math.exp(x[0]):.4g} | {math.exp(x[1]):.4g} | {n:.3g} | {b:.3g} | {sd:.3f} | "
              f"{summary([e for e, _ in err])} | {summary([e for e, g in err if g <= 1.01e-2])} |")


if __name__ == "__main__":
    main()
