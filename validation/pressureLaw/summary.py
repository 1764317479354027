#!/usr/bin/python3
"""Held-out and cross-validation summary tables (issue 13) from the JSON that
granularFit --validate / --cross-validate writes. Only the per-state errors
granularFit computed (through the core) are tabulated here; nothing of the law
is evaluated.

usage: summary.py OUT.md PHI_MIN LABEL=validation.json ...
  PHI_MIN: lowest phi of the fitted table; held-out states below it are extrapolation
  and are also tabulated without them.
"""
import json
import sys

REGIMES = ["quasi-static", "intermediate", "inertial", "all"]


def summarise(errors, tol, relative=True):
    e = [x for x in errors if x is not None]
    if not e:
        return "–"
    a = sorted(abs(x) for x in e)
    s = sorted(e)
    n = len(e)
    med = s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])
    mabs = a[n // 2] if n % 2 else 0.5 * (a[n // 2 - 1] + a[n // 2])
    within = sum(1 for x in a if x <= tol)
    if not relative:  # the inferred solid fraction: absolute
        return "%+.4f / %.4f / %.4f (%d/%d)" % (med, mabs, a[-1], within, n)
    return "%+.0f / %.0f / %.0f %% (%d/%d)" % (100 * med, 100 * mabs, 100 * a[-1], within, n)


def table(out, title, runs, keep):
    out.append("### %s\n" % title)
    out.append("Cells: median error / median |error| / max |error|, (states within 15 % for p, 3 % for eta, 0.003 for "
               "phi / states). phi: the solid fraction the constants infer from the DEM's p and rate, minus the DEM's "
               "(absolute; absent in older validation.json).\n")
    out.append("| constants | quantity | " + " | ".join(REGIMES) + " |")
    out.append("|---|---|" + "---|" * len(REGIMES))
    for label, j in runs:
        for which, name in (("tested", label), ("paper", "paper (Table II), same states")):
            t = j[which]
            states = [s for s in t["states"] if keep(s, j["tested"].get("constants", {}).get("phiC"))]
            for q, key, tol in (("p", "pError", 0.15), ("eta", "etaError", 0.03), ("phi", "phiError", 0.003)):
                if any(key not in s for s in states):
                    continue
                cells = []
                for r in REGIMES:
                    cells.append(summarise([s[key] for s in states if r == "all" or s["regime"] == r], tol, q != "phi"))
                out.append("| %s | %s | %s |" % (name, q, " | ".join(cells)))
    out.append("")


def main():
    path, phi_min = sys.argv[1], float(sys.argv[2])
    runs = []
    for arg in sys.argv[3:]:
        label, f = arg.rsplit("=", 1)
        runs.append((label, json.load(open(f))))
    out = ["# Prediction errors, summary\n",
           "Regime of a state: the largest regime weight of the constants under test (each row pair: the same "
           "states for them and for the paper's constants). Error = model/DEM - 1.\n"]
    table(out, "All states", runs, lambda s, pc: True)
    table(out, "Within the fitted phi range (phi >= %g)" % phi_min, runs, lambda s, pc: s["phi"] >= phi_min - 1e-12)
    table(out, "Quasi-static states with phi >= phiC + 0.005 (phiC of the constants under test)", runs,
          lambda s, pc: pc is not None and s["phi"] >= pc + 0.005 and s["regime"] == "quasi-static")
    open(path, "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
