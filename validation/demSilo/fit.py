#!/usr/bin/python3
"""Beverloo fit of the DEM silo runs of validation/demSilo/run.

    fit.py DIR [DIR ...] [--output OUT]

Reads D*.json (granularSilo summaries) from every DIR and fits the 2-D (per unit depth)
Beverloo law W = C rho_b sqrt(g) (D - k d)^(3/2) by weighted least squares
(Gauss-Newton on W itself, weights 1/stderr^2 from the block errors, each run
with its own measured rho_b; m = d = g = 1). Standard errors of C and k from
the covariance (J^T W J)^-1, also scaled by sqrt(chi^2/dof) when that exceeds
1. Writes OUT/fit.json, OUT/table.md, OUT/WofD.png and OUT/profiles.png (the
orifice profiles); OUT is the first DIR unless --output names another (for a
fit over runs of several silos, e.g. widths).
"""
import argparse
import bisect
import csv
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
            "file": os.path.relpath(path, folder), "path": path,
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
        rows = list(csv.DictReader(open(path.replace(".json", ".csv"))))
        runs[-1]["failed"] = sum(int(row["failed"]) for row in rows)
        runs[-1]["failed_intervals"] = sum(int(row["failed"]) > 0 for row in rows)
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
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="*", default=[os.path.join(os.path.dirname(__file__), "runs")])
    parser.add_argument("--output", help="folder for the fit, table and plots (default: the first folder)")
    args = parser.parse_args()
    folder = args.output or args.folders[0]
    os.makedirs(folder, exist_ok=True)
    runs = sorted((r for f in args.folders for r in load(f)), key=lambda r: (r["D"], r["width"]))
    if not runs:
        sys.exit("no D*.json in " + ", ".join(args.folders))
    for r in runs:  # names relative to the output folder
        r["file"] = os.path.relpath(r.pop("path"), folder)
    fit = beverloo_fit([r["D"] for r in runs], [r["W"] for r in runs], [r["se"] for r in runs],
                       [r["rho"] for r in runs]) if len(runs) >= 3 else None
    json.dump({"runs": runs, "fit": fit}, open(os.path.join(folder, "fit.json"), "w"), indent=2)

    rows = ["| D (d) | width (d) | N mobile | steady | averaged t | removed | W ± SE | W halves | W from orifice profiles "
            "| φ_bulk | W/(ρ_b √g D^1.5) | fit W | residual/SE | failed re-insertions (intervals) | CPU s | wall s "
            "| particle-steps/s |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for n, r in enumerate(runs):
        fw = "%.2f" % fit["model"][n] if fit else "–"
        fr = "%+.1f" % fit["residual_over_stderr"][n] if fit else "–"
        rows.append("| %g | %g | %d | %s | %.0f–%.0f | %d | %.2f ± %.2f | %.2f / %.2f | %.2f ± %.2f | %.3f | %.3f ± %.3f "
                    "| %s | %s | %d (%d) | %.0f | %.0f | %.2g |"
                    % (r["D"], r["width"], r["mobile"], "yes" if r["steady"] else "no", r["from"], r["to"], r["removed"],
                       r["W"], r["se"], r["W1"], r["W2"], r["Wp"], r["Wp_se"], r["phi"], r["bev"], r["bev_se"],
                       fw, fr, r["failed"], r["failed_intervals"], r["cpu"], r["wall"], r["rate"]))
    text = "\n".join(rows) + "\n"
    if fit:
        text += ("\nBeverloo fit W = C ρ_b √g (D − k d)^1.5 (weighted by 1/SE², %d runs): C = %.4f ± %.4f, "
                 "k = %.3f ± %.3f (errors scaled by √(χ²/dof) = %.2f: C ± %.4f, k ± %.3f), corr(C, k) = %.3f, "
                 "χ² = %.2f for %d dof.\n"
                 % (len(runs), fit["C"], fit["C_stderr"], fit["k"], fit["k_stderr"],
                    math.sqrt(max(1.0, fit["chi2"] / fit["dof"])) if fit["dof"] > 0 else 1.0,
                    fit["C_stderr_scaled"], fit["k_stderr_scaled"], fit["correlation"], fit["chi2"], fit["dof"]))
    # The rate in windows of 5 sqrt(d/g) from the time series (cumulative counts).
    text += "\nW in windows of 5 sqrt(d/g) after the opening (from the cumulative count of the time series):\n\n"
    edges = None
    for r in runs:
        t, n = [], []
        for row in csv.DictReader(open(os.path.join(folder, r["file"].replace(".json", ".csv")))):
            t.append(float(row["time"]))
            n.append(int(row["removed"]))
        windows = []
        for a in np.arange(0.0, t[-1] - 1e-9, 5.0):
            i, j = bisect.bisect_left(t, a), bisect.bisect_left(t, a + 5.0) - 1
            windows.append((a, (n[j] - n[i]) / ((t[j] - t[i]) * r["depth"]) if j > i else float("nan")))
        if edges is None:
            edges = [a for a, _ in windows]
            text += "| D | " + " | ".join("%g–%g" % (a, a + 5) for a in edges) + " |\n"
            text += "|---|" + "---|" * len(edges) + "\n"
        text += "| %g (width %g) | " % (r["D"], r["width"]) + " | ".join("%.1f" % w for _, w in windows) + " |\n"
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
    widths = sorted({r["width"] for r in runs})
    fig.suptitle("DEM silo, width %s d, depth %g d, fill %g d, μ = 0.5, K = 2e5, e = 0.88" %
                 (" and ".join("%g" % w for w in widths), r0["depth"], r0["fill"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "WofD.png"), dpi=110)

    # Orifice profiles (slab |z| < 1 d around the floor top).
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for n, r in enumerate(runs):
        rows = list(csv.DictReader(open(os.path.join(folder, r["file"].replace(".json", "-profiles.csv")))))
        x = np.array([float(q["x"]) for q in rows])
        keep = np.abs(x) < r["D"] / 2 + 6
        for a, field in ((ax[0], "vz"), (ax[1], "phi")):
            y = np.array([float(q[field]) for q in rows])
            e = np.array([float(q[field + "_stderr"]) for q in rows])
            a.errorbar(x[keep] / r["D"], y[keep], yerr=e[keep], fmt="o-", ms=3, capsize=2,
                       label="D = %g d, width %g d" % (r["D"], r["width"]))
    ax[0].set_ylabel("mass-weighted v$_z$ (√(g d)), slab |z| < 1 d")
    ax[1].set_ylabel("φ, slab |z| < 1 d")
    for a in ax:
        a.set_xlabel("x / D (orifice edges at ±0.5)")
        a.axvline(-0.5, color="0.7", lw=0.8)
        a.axvline(0.5, color="0.7", lw=0.8)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "profiles.png"), dpi=110)


if __name__ == "__main__":
    main()
