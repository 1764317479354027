#!/usr/bin/python3
"""Where the pressure law and our DEM part ways (issue 13, deliverable 1).

Reads fit.json of granularFit (every state with the model's pHat, its ln
residual and its dominant regime, and the model curves, all evaluated by
granularFit through the constitutive core: nothing of the law is recomputed
here) and writes
  residuals.md   ln(pHat_DEM / pHat_model) per mu and regime, and per phi band and rate
  misfit.png     Fig. 1 of the paper (isochores, mu = 0.5) with the residuals below,
                 the residual map over phi - phiC for every mu, eta against I (Fig. 4)

usage: residuals.py fit.json outdir [mu]
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REGIMES = ["quasi-static", "intermediate", "inertial"]
BANDS = [(-1.0, -0.03), (-0.03, -0.01), (-0.01, -0.005), (-0.005, 0.0),
         (0.0, 0.005), (0.005, 0.01), (0.01, 0.03), (0.03, 1.0)]


def band_name(b):
    lo, hi = b
    if lo <= -1.0:
        return "< %+.3f" % hi
    if hi >= 1.0:
        return ">= %+.3f" % lo
    return "[%+.3f, %+.3f)" % (lo, hi)


def stats(values):
    if not values:
        return None
    n = len(values)
    mean = sum(values) / n
    rms = math.sqrt(sum(v * v for v in values) / n)
    return n, mean, rms, max(abs(v) for v in values)


def cell(values):
    s = stats(values)
    return "–" if s is None else "%+.2f / %.2f (%d)" % (s[1], s[2], s[0])


def main():
    fit_path, outdir = sys.argv[1], sys.argv[2]
    report_mu = float(sys.argv[3]) if len(sys.argv) > 3 else 0.5
    fit = json.load(open(fit_path))
    phic = {f["mu"]: f["phiC"]["used"]["value"] for f in fit["frictions"]}
    points = fit["points"]
    for p in points:
        p["dphi"] = p["phi"] - phic[p["mu"]]
    mus = sorted(phic)
    rates = sorted({p["gammaHat"] for p in points})
    out = []
    out.append("# Residuals of the pressure law: ln(pHat_DEM / pHat_model)\n")
    out.append("From `%s` (%d states fitted; %d left out by the overlap bound). Positive: the model "
               "under-predicts p. Regime: the largest of the core's regime weights at the state, with that "
               "mu's fitted constants. Cells: mean / rms (states).\n" % (
                   fit["source"], fit["states"], fit["leftOutByOverlap"]))
    out.append("## Per friction coefficient and regime\n")
    out.append("| mu | phiC | " + " | ".join(REGIMES) + " | all |")
    out.append("|---|---|" + "---|" * (len(REGIMES) + 1))
    for mu in mus + [None]:
        mine = [p for p in points if mu is None or abs(p["mu"] - mu) < 1e-9]
        row = ["all" if mu is None else "%g" % mu, "–" if mu is None else "%.4f" % phic[mu]]
        for r in REGIMES:
            row.append(cell([p["lnPResidual"] for p in mine if p["regime"] == r]))
        row.append(cell([p["lnPResidual"] for p in mine]))
        out.append("| " + " | ".join(row) + " |")
    out.append("")
    for title, mine in (("all mu", points),
                        ("mu = %g" % report_mu, [p for p in points if abs(p["mu"] - report_mu) < 1e-9])):
        out.append("## Per band of phi - phiC and rate (%s)\n" % title)
        out.append("| phi - phiC | " + " | ".join("%g" % g for g in rates) + " | all rates |")
        out.append("|---|" + "---|" * (len(rates) + 1))
        for b in BANDS:
            inband = [p for p in mine if b[0] <= p["dphi"] < b[1]]
            row = [band_name(b)]
            for g in rates:
                row.append(cell([p["lnPResidual"] for p in inband if abs(p["gammaHat"] / g - 1) < 1e-9]))
            row.append(cell([p["lnPResidual"] for p in inband]))
            out.append("| " + " | ".join(row) + " |")
        out.append("")
    open(os.path.join(outdir, "residuals.md"), "w").write("\n".join(out) + "\n")

    fig, axes = plt.subplots(2, 2, figsize=(12, 9.5))
    # (a) Fig. 1: isochores at report_mu, data and the model's lines.
    ax = axes[0][0]
    iso = [s for s in fit["curves"]["isochores"] if abs(s["mu"] - report_mu) < 1e-9][0]
    mine = [p for p in points if abs(p["mu"] - report_mu) < 1e-9]
    cmap = plt.get_cmap("viridis")
    lines = iso["lines"]
    for i, line in enumerate(lines):
        c = cmap(i / max(1, len(lines) - 1))
        ax.loglog(line["gammaHat"], line["pHat"], "-", color=c, lw=0.8)
        pts = [p for p in mine if abs(p["phi"] - line["phi"]) < 1e-9]
        ax.plot([p["gammaHat"] for p in pts], [p["pHat"] for p in pts], "o", ms=3.5, color=c)
    ax.set_xlabel("gammaHat")
    ax.set_ylabel("p d/k")
    ax.set_title("mu = %g: isochores phi = %.3f ... %.3f (Fig. 1), model lines" %
                 (report_mu, lines[0]["phi"], lines[-1]["phi"]), fontsize=9)
    # (b) residuals of (a) against rate, coloured by phi - phiC.
    ax = axes[1][0]
    sc = ax.scatter([p["gammaHat"] for p in mine], [p["lnPResidual"] for p in mine],
                    c=[p["dphi"] for p in mine], cmap="coolwarm", s=14, vmin=-0.03, vmax=0.03)
    ax.set_xscale("log")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("gammaHat")
    ax.set_ylabel("ln(p_DEM / p_model)")
    ax.set_title("mu = %g: residuals of the isochores" % report_mu, fontsize=9)
    fig.colorbar(sc, ax=ax, label="phi - phiC")
    # (c) residual map over phi - phiC, all mu, by regime.
    ax = axes[0][1]
    markers = {"quasi-static": "s", "intermediate": "o", "inertial": "^"}
    norm = matplotlib.colors.LogNorm(vmin=min(rates), vmax=max(rates))
    for r in REGIMES:
        pts = [p for p in points if p["regime"] == r]
        sc = ax.scatter([p["dphi"] for p in pts], [p["lnPResidual"] for p in pts], c=[p["gammaHat"] for p in pts],
                        cmap="plasma", norm=norm, marker=markers[r], s=12, label=r)
    ax.axhline(0, color="k", lw=0.6)
    ax.axvline(0, color="grey", lw=0.6, ls=":")
    ax.set_xlabel("phi - phiC(mu)")
    ax.set_ylabel("ln(p_DEM / p_model)")
    ax.set_title("every mu: residual by regime (marker) and rate (colour)", fontsize=9)
    ax.legend(fontsize=7)
    fig.colorbar(sc, ax=ax, label="gammaHat")
    # (d) Fig. 4: eta against I at report_mu, data and the model at each state.
    ax = axes[1][1]
    withEta = [p for p in mine if "eta" in p]
    sc = ax.scatter([p["I"] for p in withEta], [p["eta"] for p in withEta], c=[p["gammaHat"] for p in withEta],
                    cmap="plasma", norm=norm, s=14, label="DEM")
    ax.plot([p["I"] for p in withEta], [p["etaModel"] for p in withEta], "k+", ms=5, label="model at the state")
    ax.set_xscale("log")
    ax.set_xlabel("I")
    ax.set_ylabel("eta = tau/p")
    ax.set_title("mu = %g: eta against I (Fig. 4)" % report_mu, fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "misfit.png"), dpi=100)


if __name__ == "__main__":
    main()
