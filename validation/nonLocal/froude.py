"""A Froude-number stop on the short-length law, tested in 1-D (called by analysis.py; a section of results.md and
froude.png).

The DEM's flowing layers follow the non-local law at the velocities' short amplitude down to their stop, and stop
at a finite speed (Pouliquen's flow rule u/sqrt(g h) = beta h/h_stop is finite at h_stop). So test the simplest
criterion of that kind: a layer stops where the steady flow of the law would have u_mean/sqrt(g h) < Fr_c. h_stop(theta)
is then the height at which the 1-D layer's (layerFlowProfile non-local-chute, the velocities' A, g = 0 at the base)
Froude number is Fr_c; Fr_c is fitted to the closed brackets (least squares in ln h at their geometric midpoints,
sigma = ln(hi/lo)/sqrt(12), as the other bracket fits). The same with the local law (A = 0) for contrast. Not a
continuum model: a layer-scale check of whether such a criterion could carry the DEM's stopping heights.
Model numbers come from layerFlowProfile, never from here.
"""

import math
import os
import subprocess
import sys

import numpy as np
from scipy.optimize import minimize_scalar

import analysis as an  # noqa: E402  (the caller: units, the 1-D layers, the brackets)

POINTS = 401
HEIGHTS = np.geomspace(2.0, 60.0, 36)  # [d]: each angle's Froude number on this grid, interpolated in ln h


def froude_curve(consts, ratio, angle, amplitude, rho):
    """(h [d], u_mean / sqrt(g h)) of the steady 1-D layers at this angle; non-finite where the solve fails."""
    out = []
    for h in HEIGHTS:
        try:
            L = an.layer(dict(consts, _rho=rho), ratio, h, angle, amplitude, points=POINTS)
            out.append(L["mean"] / an.V / math.sqrt(h))
        except subprocess.CalledProcessError:  # a failed solve: left out of the interpolation
            out.append(float("nan"))
    return HEIGHTS, np.array(out)


def height_at(curve, fr):
    """The smallest h at which the Froude number reaches fr (linear in ln h, ln Fr), nan if never."""
    h, f = curve
    ok = np.isfinite(f) & (f > 0)
    h, f = h[ok], f[ok]
    for i in range(len(h) - 1):
        if f[i] <= fr <= f[i + 1]:
            w = (math.log(fr) - math.log(f[i])) / (math.log(f[i + 1]) - math.log(f[i]))
            return math.exp((1 - w) * math.log(h[i]) + w * math.log(h[i + 1]))
    return float("nan")


def fit(curves, closed):
    theta, y, sigma = an.bracket_data(closed)

    def chi2(lnFr):
        h = [height_at(curves[a], math.exp(lnFr)) for a in theta]
        return sum(((math.log(v) - yi) / s) ** 2 if math.isfinite(v) else 1e4 for v, yi, s in zip(h, y, sigma))

    best = minimize_scalar(chi2, bounds=(math.log(0.01), math.log(1.0)), method="bounded", options=dict(xatol=1e-5))
    lnFr, chiMin = best.x, best.fun
    step = 1e-3
    curvature = (chi2(lnFr + step) - 2 * chiMin + chi2(lnFr - step)) / step ** 2
    dof = max(len(closed) - 1, 1)
    err = math.sqrt(2.0 / curvature) * math.sqrt(max(1.0, chiMin / dof)) if curvature > 0 else float("nan")
    Fr = math.exp(lnFr)
    h = [height_at(curves[a], Fr) for a in theta]
    return dict(Fr=Fr, errFr=Fr * err, chi2=chiMin, dof=dof, hStop=h,
                misfit=[an.bracket_misfit(v, lo, hi) if math.isfinite(v) else math.inf
                        for v, (_, lo, hi) in zip(h, closed)])


def run(consts, ratio, closed, b, amplitudeVelocities, rho=1450.0):
    """Fr_c fitted for the velocities' A and for the local law; their h_stop at every bracket's angle."""
    M = dict(models=[])
    for label, A in ((f"A = {amplitudeVelocities:.3f} (velocities)", amplitudeVelocities), ("local", 0.0)):
        curves = {a: froude_curve(consts, ratio, a, A, rho) for a in b}
        F = fit(curves, closed)
        F.update(label=label, A=A, curves=curves,
                 hAll={a: height_at(curves[a], F["Fr"]) for a in b})
        print(f"froude: {label}: Fr_c = {F['Fr']:.4f}, chi2 {F['chi2']:.1f}", file=sys.stderr)
        M["models"].append(F)
    return M


def write(w, M, closed, b):
    pct = an.pct
    A, chi2A = M["A"], M["chi2A"]
    w("\n## A Froude stop on the short-length law: the flowing law and a stopping criterion\n")
    w("The laws that fit the DEM's flowing layers (the velocities' A, the local law) have no h_stop near the DEM's, "
      "and every variant that gave them one slowed the flowing layers. But the DEM's layers stop at a finite speed "
      "(Pouliquen's flow rule u/sqrt(g h) = beta h/h_stop is finite at h_stop). The simplest criterion of that kind: "
      "a layer stops where the law's own steady flow has u_mean/sqrt(g h) below Fr_c. h_stop(theta) is then the "
      "height where the 1-D layer's Froude number reaches Fr_c (`froude.py`: layers of %d nodes on %d heights from "
      "%g to %g d per angle, interpolated in ln h); Fr_c fitted to the %d closed brackets as A was above. A check of "
      "the criterion at the layer scale, not a continuum model (the criterion needs the layer's depth).\n"
      % (POINTS, len(HEIGHTS), HEIGHTS[0], HEIGHTS[-1], len(closed)))
    w("| law | Fr_c | chi^2 brackets (dof) | h_stop within 10 % | worst misfit | the law's own u_s r.m.s. error "
      "(the chain's 8 states) |")
    w("|---|---|---|---|---|---|")
    for F, rmsU in zip(M["models"], (M["rmsVelocityFit"], M["rmsLocal"])):
        worst = max(F["misfit"], key=abs)
        w(f"| {F['label']} | {F['Fr']:.4f} ± {F['errFr']:.4f} | {F['chi2']:.1f} ({F['dof']}) | "
          f"{sum(abs(m) <= an.GOAL_H for m in F['misfit'])} of {len(closed)} | {pct(worst)} | {100 * rmsU:.1f} % |")
    w(f"\nFor comparison, the closed form at the brackets' A = {A:.3f}: chi^2 {chi2A:.1f} "
      f"({len(closed) - 1} dof).\n")
    w("| theta | DEM h_stop bracket [d] | " + " | ".join(f"{F['label']}: h_stop (misfit) [d]" for F in M["models"])
      + " |")
    w("|---|---|" + "---|" * len(M["models"]))
    for k, (a, lo, hi) in enumerate(closed):
        w(f"| {a:g} | {lo:.2f}–{hi:.2f} | " + " | ".join(f"{F['hStop'][k]:.2f} ({pct(F['misfit'][k])})"
                                                      for F in M["models"]) + " |")
    opened = [(a, x["flow"]) for a, x in b.items() if x["stop"] is None]
    if opened:
        w("\nAt the open brackets (the DEM flows at " + ", ".join(f"{a:g}°: {h:.2f} d" for a, h in opened) + "): "
          + "; ".join(f"{F['label']} h_stop " + ", ".join(f"{F['hAll'][a]:.2f} d" for a, _ in opened)
                      for F in M["models"]) + ".")
    first = M["models"][0]
    w(f"\n**Answer.** With the velocities' short amplitude a single Fr_c = {first['Fr']:.3f} puts h_stop within 10 % "
      f"of {sum(abs(m) <= an.GOAL_H for m in first['misfit'])} of the {len(closed)} closed brackets (worst "
      f"{pct(max(first['misfit'], key=abs))}), while the law keeps its flowing layers "
      f"({100 * M['rmsVelocityFit']:.1f} % r.m.s. on the chain's 8 states; held out: "
      "[thinLayers](thinLayers/README.md)): the DEM's stopping heights are those of a Froude number of the "
      "flowing law, not of its cooperativity length. Its local, continuum form (Fr ~ I h/d in a Bagnold layer, "
      "h ~ p/(rho g)) is the amplitude by stress above.\n")
    w("![h_stop: DEM against the Froude stop](froude.png)\n")


def plot(M, b, closed, here):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    for a, lo, hi in closed:
        ax[0].plot([a, a], [lo, hi], "k-", lw=3)
    for a, x in b.items():
        if x["stop"] is None and x["flow"] is not None:
            ax[0].plot([a], [x["flow"]], "kv")
    for F, style in zip(M["models"], ("bo-", "rs--")):
        angles = sorted(F["hAll"])
        ax[0].plot(angles, [F["hAll"][a] for a in angles], style, label=f"{F['label']}, Fr_c = {F['Fr']:.3f}")
    ax[0].set_xlabel("theta [deg]")
    ax[0].set_ylabel("h_stop [d]")
    ax[0].set_yscale("log")
    ax[0].set_title("DEM stop/flow brackets (black) and the Froude stop")
    ax[0].legend(fontsize=7)
    F = M["models"][0]
    for a in sorted(F["curves"]):
        h, f = F["curves"][a]
        ax[1].plot(h, f, "-", label=f"{a:g}°")
    ax[1].axhline(F["Fr"], color="k", ls=":", label=f"Fr_c = {F['Fr']:.3f}")
    ax[1].set_xscale("log")
    ax[1].set_yscale("log")
    ax[1].set_ylim(1e-3, 5.0)
    ax[1].set_xlabel("h [d]")
    ax[1].set_ylabel("u_mean / sqrt(g h)")
    ax[1].set_title(f"{F['label']}: the steady layers' Froude number")
    ax[1].legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(here, "froude.png"), dpi=100)
    plt.close(fig)
