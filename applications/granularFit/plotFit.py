#!/usr/bin/python3
"""Plots of a granularFit result: reads fit.json (states, residuals and the model
curves evaluated by granularFit through the constitutive core; nothing of the
model is recomputed here) and writes PNGs into the output directory.

usage: plotFit.py fit.json outdir
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def by_mu(points, mu):
    return [p for p in points if abs(p["mu"] - mu) < 1e-9]


def colours(n):
    cmap = plt.get_cmap("viridis")
    return [cmap(i / max(1, n - 1)) for i in range(n)]


def save(fig, outdir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, name), dpi=110)
    plt.close(fig)


def panels(n):
    fig, axes = plt.subplots(1, n, figsize=(5.2 * n, 4.4), squeeze=False)
    return fig, axes[0]


def isochores(fit, outdir):
    sets = fit["curves"]["isochores"]
    fig, axes = panels(len(sets))
    for ax, s in zip(axes, sets):
        pts = by_mu(fit["points"], s["mu"])
        for line, c in zip(s["lines"], colours(len(s["lines"]))):
            ax.loglog(line["gammaHat"], line["pHat"], "-", color=c, lw=1)
            mine = [p for p in pts if abs(p["phi"] - line["phi"]) < 1e-9]
            ax.errorbar([p["gammaHat"] for p in mine], [p["pHat"] for p in mine],
                        yerr=[p["pHatErr"] or 0 for p in mine], fmt="o", ms=4, color=c,
                        label="phi = %.3f" % line["phi"])
        ax.set_xlabel("gammaHat")
        ax.set_ylabel("p d/k")
        ax.set_title("mu = %g, phiC = %.4f (Fig. 1)" % (s["mu"], s["phiC"]))
        ax.legend(fontsize=6, ncol=2)
    save(fig, outdir, "isochores.png")


def collapse(fit, outdir):
    sets = fit["curves"]["isochores"]
    fig, axes = panels(len(sets))
    for ax, s in zip(axes, sets):
        col = s["collapse"]
        a, b = col["a"], col["b"]
        for side, style in (("above", "-"), ("below", "--")):
            ax.loglog(col[side]["gammaHatStar"], col[side]["pStar"], "k" + style, lw=1,
                      label="model, phi %s phiC" % (">" if side == "above" else "<"))
        for p in by_mu(fit["points"], s["mu"]):
            d = abs(p["phi"] - s["phiC"])
            if d == 0:
                continue
            ax.loglog(p["gammaHat"] / d ** b, p["pHat"] / d ** a, "o" if p["phi"] > s["phiC"] else "s",
                      ms=3, color="C0" if p["phi"] > s["phiC"] else "C3")
        ax.set_xlabel("gammaHat / |phi - phiC|^%.3g" % b)
        ax.set_ylabel("pHat / |phi - phiC|^%.3g" % a)
        ax.set_title("collapse, mu = %g (Fig. 5)" % s["mu"])
        ax.legend(fontsize=7)
    save(fig, outdir, "collapse.png")


def stress_ratio(fit, outdir):
    if not any("eta" in p for p in fit["points"]):
        return
    for name, key, model_key, title in (("etaI.png", "eta", None, "eta vs I, hard-particle curve (Fig. 4)"),
                                        ("etaStar.png", "etaStar", "etaStarModel", "eta* = eta - etaS + etaSoft (Fig. 6b)")):
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for curve, c in zip(fit["curves"]["etaHard"], colours(len(fit["curves"]["etaHard"]))):
            pts = [p for p in by_mu(fit["points"], curve["mu"]) if key in p]
            y = curve["etaHard"] if model_key is None else [e - curve["etaS"] for e in curve["etaHard"]]
            ax.semilogx(curve["I"], y, "-", color=c, label="model mu = %g" % curve["mu"])
            sc = ax.scatter([p["I"] for p in pts], [p[key] for p in pts], c=[p["gammaHat"] for p in pts],
                            norm=matplotlib.colors.LogNorm(), s=12, cmap="plasma", edgecolors=c, linewidths=0.5)
        fig.colorbar(sc, ax=ax, label="gammaHat")
        ax.set_xlabel("I")
        ax.set_ylabel(key)
        ax.set_title(title)
        ax.legend(fontsize=7)
        save(fig, outdir, name)


def regime_map(fit, outdir):
    m = fit["curves"]["regimeMap"]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    mesh = ax.pcolormesh(m["gammaHat"], m["phi"], m["regime"], shading="nearest", cmap="Pastel1", vmin=0, vmax=2)
    cbar = fig.colorbar(mesh, ax=ax, ticks=[0, 1, 2])
    cbar.ax.set_yticklabels(m["names"])
    pts = by_mu(fit["points"], fit["reportMu"])
    marks = {"quasi-static": "^", "intermediate": "o", "inertial": "v"}
    for name, mk in marks.items():
        sel = [p for p in pts if p["regime"] == name]
        ax.scatter([p["gammaHat"] for p in sel], [p["phi"] for p in sel], marker=mk, s=14, c="k",
                   label="states (model regime: %s)" % name)
    ax.set_xscale("log")
    ax.set_xlabel("gammaHat")
    ax.set_ylabel("phi")
    ax.set_title("dominant regime of the fitted law, mu = %g (Fig. 2)" % fit["reportMu"])
    ax.legend(fontsize=6)
    save(fig, outdir, "regimeMap.png")


def residuals(fit, outdir):
    has_eta = any("etaResidual" in p for p in fit["points"])
    fig, axes = panels(2 if has_eta else 1)
    pts = fit["points"]
    axes[0].scatter([p["gammaHat"] for p in pts], [p["lnPResidual"] for p in pts], c=[p["phi"] for p in pts], s=10)
    axes[0].set_xscale("log")
    axes[0].axhline(0, color="k", lw=0.5)
    axes[0].set_xlabel("gammaHat")
    axes[0].set_ylabel("ln pHat - ln pHat(model)")
    if has_eta:
        sel = [p for p in pts if "etaResidual" in p]
        sc = axes[1].scatter([p["I"] for p in sel], [p["etaResidual"] for p in sel], c=[p["phi"] for p in sel], s=10)
        axes[1].set_xscale("log")
        axes[1].axhline(0, color="k", lw=0.5)
        axes[1].set_xlabel("I")
        axes[1].set_ylabel("eta - eta(model)")
        fig.colorbar(sc, ax=axes[1], label="phi")
    save(fig, outdir, "residuals.png")


def barker(fit, outdir):
    b = fit["curves"]["barker"]
    w = fit["wellPosedness"]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.semilogx(b["I"], b["C"], "k-")
    ax.axhline(0, color="r", lw=0.8)
    if w["wellPosedUpper"] > 0:
        ax.axvspan(w["wellPosedLower"], w["wellPosedUpper"], color="g", alpha=0.15,
                   label="well posed %.3g < I < %.3g" % (w["wellPosedLower"], w["wellPosedUpper"]))
        ax.legend()
    ax.set_xlabel("I")
    ax.set_ylabel("C(I) (ill posed where C > 0)")
    ax.set_title("Barker et al. (2015) criterion, mu = %g" % fit["reportMu"])
    save(fig, outdir, "barker.png")


def fluctuations(fit, outdir):
    if not any(p["sigmaPOverP"] is not None for p in fit["points"]):
        return
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for f, c in zip(fit["frictions"], colours(len(fit["frictions"]))):
        est = f["phiC"]
        peak = est["fluctuationPeak"]
        pts = [p for p in by_mu(fit["points"], f["mu"]) if p["sigmaPOverP"] is not None]
        if not pts:
            continue
        rate = peak["gammaHat"] if "gammaHat" in peak else min(p["gammaHat"] for p in pts)
        pts = [p for p in pts if abs(p["gammaHat"] - rate) <= 1e-6 * rate]
        if "value" in peak:
            ax.axvline(peak["value"], color=c, ls=":")
        pts.sort(key=lambda p: p["phi"])
        ax.plot([p["phi"] for p in pts], [p["sigmaPOverP"] for p in pts], "o-", color=c, ms=4,
                label="mu = %g" % f["mu"])
        ax.axvline(est["used"]["value"], color=c, ls="--")
    ax.set_xlabel("phi")
    ax.set_ylabel("sigma_p / p")
    ax.set_title("sigma_p/p at the lowest rate: peak fit (dotted), separatrix phiC (dashed)", fontsize=9)
    ax.legend(fontsize=7)
    save(fig, outdir, "fluctuations.png")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        fit = json.load(f)
    outdir = sys.argv[2]
    for plot in (isochores, collapse, stress_ratio, regime_map, residuals, barker, fluctuations):
        plot(fit, outdir)


if __name__ == "__main__":
    main()
