#!/usr/bin/python3
"""Beverloo fit of the DEM silo runs of validation/demSilo/run.

    fit.py DIR

Reads DIR/D*.json (granularSilo summaries) and fits the 2-D (per unit depth)
Beverloo law W = C rho_b sqrt(g) (D - k d)^(3/2) by weighted least squares
(Gauss-Newton on W itself, weights 1/stderr^2 from the block errors, each run
with its own measured rho_b; m = d = g = 1). Standard errors of C and k from
the covariance (J^T W J)^-1, also scaled by sqrt(chi^2/dof) when that exceeds
1. Writes DIR/fit.json, DIR/table.md and DIR/WofD.png.
"""
import glob
import json
import math
import os
import sys

import numpy as np


def load(folder):
    runs = []
    for path in sorted(glob.glob(os.path.join(folder, "D*.json"))):
        j = json.load(open(path))
        r, m, i = j["results"], j["metadata"], j["input"]
        runs.append({
            "file": os.path.basename(path),
            "D": i["orifice"], "width": i["width"], "depth": i["depth"], "fill": i["fill"],
            "time": i["time"], "transient": i["transient"], "settle_time": i["settle_time"],
            "W": r["W"]["mean"], "se": r["W"]["stderr"],
            "W1": r["W_first_half"]["mean"], "W2": r["W_second_half"]["mean"],
            "Wp": r["W_orifice_profile"]["mean"], "Wp_se": r["W_orifice_profile"]["stderr"],
            "steady": r["steady"], "from": r["averaged_from"], "to": r["averaged_to"],
            "removed": r["removed"], "phi": r["phi_bulk"], "rho": r["rho_bulk"],
            "bev": r["beverloo"]["mean"], "bev_se": r["beverloo"]["stderr"],
            "mobile": m["mobile_particles"], "frozen": m["wall_particles"] + m["floor_particles"],
            "cpu": m["cpu_time_s"], "wall": m["wall_time_s"], "settle_s": m["settle_time_s"],
            "run_s": m["run_time_s"], "rate": m["particle_steps_per_s"], "settled": m["settled"],
            "settle_ke": m["settle_kinetic_energy"], "settle_used": m["settle_time_used"],
            "version": m["version"], "complete": m["complete"],
            "wall_rough": m["wall_roughness"], "floor_rough": m["floor_roughness"],
        })
    runs.sort(key=lambda x: x["D"])
    return runs


def beverloo_fit(D, W, se, rho):
    """Weighted least squares of W = C rho (D - k)^1.5 for (C, k)."""
    D, W, se, rho = map(np.asarray, (D, W, se, rho))
    w = 1.0 / se**2
    # Start: the line (W/rho)^(2/3) = C^(2/3) (D - k).
    y = (W / rho) ** (2.0 / 3.0)
    a, b = np.polyfit(D, y, 1)
    C, k = a**1.5, -b / a
    for _ in range(100):
        base = np.clip(D - k, 1e-9, None)
        model = C * rho * base**1.5
        J = np.column_stack([rho * base**1.5, -1.5 * C * rho * base**0.5])
        A = J.T @ (w[:, None] * J)
        step = np.linalg.solve(A, J.T @ (w * (W - model)))
        C, k = C + step[0], k + step[1]
        if np.all(np.abs(step) < 1e-13 * (1 + np.abs([C, k]))):
            break
    base = D - k
    model = C * rho * base**1.5
    J = np.column_stack([rho * base**1.5, -1.5 * C * rho * base**0.5])
    cov = np.linalg.inv(J.T @ (w[:, None] * J))
    chi2 = float(np.sum(w * (W - model) ** 2))
    dof = len(D) - 2
    scale = max(1.0, chi2 / dof) if dof > 0 else 1.0
    return {
        "C": C, "k": k,
        "C_stderr": math.sqrt(cov[0, 0]), "k_stderr": math.sqrt(cov[1, 1]),
        "C_stderr_scaled": math.sqrt(cov[0, 0] * scale), "k_stderr_scaled": math.sqrt(cov[1, 1] * scale),
        "correlation": cov[0, 1] / math.sqrt(cov[0, 0] * cov[1, 1]),
        "chi2": chi2, "dof": dof,
        "model": model.tolist(), "residual": (W - model).tolist(),
        "residual_over_stderr": ((W - model) / se).tolist(),
    }


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "runs")
    runs = load(folder)
    if not runs:
        sys.exit("no D*.json in " + folder)
    fit = beverloo_fit([r["D"] for r in runs], [r["W"] for r in runs], [r["se"] for r in runs],
                       [r["rho"] for r in runs]) if len(runs) >= 3 else None
    json.dump({"runs": runs, "fit": fit}, open(os.path.join(folder, "fit.json"), "w"), indent=2)

    rows = ["| D (d) | N mobile | steady | averaged t | removed | W ± SE | W halves | W from orifice profiles "
            "| φ_bulk | W/(ρ_b √g D^1.5) | fit W | residual/SE | CPU s | wall s | particle-steps/s |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for n, r in enumerate(runs):
        fw = "%.2f" % fit["model"][n] if fit else "–"
        fr = "%+.1f" % fit["residual_over_stderr"][n] if fit else "–"
        rows.append("| %g | %d | %s | %.0f–%.0f | %d | %.2f ± %.2f | %.2f / %.2f | %.2f ± %.2f | %.3f | %.3f ± %.3f "
                    "| %s | %s | %.0f | %.0f | %.2g |"
                    % (r["D"], r["mobile"], "yes" if r["steady"] else "no", r["from"], r["to"], r["removed"],
                       r["W"], r["se"], r["W1"], r["W2"], r["Wp"], r["Wp_se"], r["phi"], r["bev"], r["bev_se"],
                       fw, fr, r["cpu"], r["wall"], r["rate"]))
    text = "\n".join(rows) + "\n"
    if fit:
        text += ("\nBeverloo fit W = C ρ_b √g (D − k d)^1.5 (weighted by 1/SE², %d runs): C = %.4f ± %.4f, "
                 "k = %.3f ± %.3f (errors scaled by √(χ²/dof) = %.2f: C ± %.4f, k ± %.3f), corr(C, k) = %.3f, "
                 "χ² = %.2f for %d dof.\n"
                 % (len(runs), fit["C"], fit["C_stderr"], fit["k"], fit["k_stderr"],
                    math.sqrt(max(1.0, fit["chi2"] / fit["dof"])) if fit["dof"] > 0 else 1.0,
                    fit["C_stderr_scaled"], fit["k_stderr_scaled"], fit["correlation"], fit["chi2"], fit["dof"]))
    open(os.path.join(folder, "table.md"), "w").write(text)
    print(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    D = np.array([r["D"] for r in runs])
    W = np.array([r["W"] for r in runs])
    se = np.array([r["se"] for r in runs])
    ax[0].errorbar(D, W, yerr=se, fmt="o", capsize=3, label="DEM (granularSilo), block errors")
    ax[0].plot(D, [r["Wp"] for r in runs], "x", color="C2", label="from the orifice profiles")
    if fit:
        rho = np.mean([r["rho"] for r in runs])
        Dd = np.linspace(max(fit["k"], 0) + 0.01, D.max() * 1.05, 200)
        ax[0].plot(Dd, fit["C"] * rho * (Dd - fit["k"]) ** 1.5, "-", color="C1",
                   label="Beverloo C = %.3f, k = %.2f (mean ρ_b)" % (fit["C"], fit["k"]))
    ax[0].set_xlabel("orifice D (d)")
    ax[0].set_ylabel("W, mass rate per unit depth (m g$^{1/2}$ d$^{-3/2}$)")
    ax[0].set_xlim(0, D.max() * 1.1)
    ax[0].set_ylim(0, None)
    ax[0].legend(fontsize=8)
    ax[1].errorbar(D, [r["bev"] for r in runs], yerr=[r["bev_se"] for r in runs], fmt="o", capsize=3,
                   label="W / (ρ_b √g D^1.5)")
    if fit:
        Dd = np.linspace(D.min() * 0.9, D.max() * 1.05, 200)
        ax[1].plot(Dd, fit["C"] * (1 - fit["k"] / Dd) ** 1.5, "-", color="C1", label="C (1 − k/D)^1.5")
    ax[1].set_xlabel("orifice D (d)")
    ax[1].set_ylabel("W / (ρ_b √g D$^{3/2}$)")
    ax[1].legend(fontsize=8)
    r0 = runs[0]
    fig.suptitle("DEM silo, width %g d, depth %g d, fill %g d, μ = 0.5, K = 2e5, e = 0.88" %
                 (r0["width"], r0["depth"], r0["fill"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "WofD.png"), dpi=110)


if __name__ == "__main__":
    main()
