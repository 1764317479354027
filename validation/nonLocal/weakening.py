"""A rate-weakening fluidity law near rest: a subcritical (abrupt, hysteretic) stop, tested in 1-D
(called by analysis.py; a section of results.md and weakening.png).

The core's optional term ((4) of nonLocalFluidity.hpp): etaG(I) = max(eta(I), mu_s) + Delta exp(-I/I_w).
The model's h_stop is the saddle-node of the flowing branch (layerFlowProfile stopping --weakening: a
bisection in h of 1-D layers started from the local profile, the lowering protocol), h_start the linear
threshold of the rest state at mu_s + Delta. Fitted: (A, Delta, I_w) jointly to the closed brackets and the
chain's 8 steady surface velocities (as the robin joint fit), to the brackets alone, and (Delta, I_w) to the
brackets at the A the velocities alone want. Model numbers come from layerFlowProfile, never from here.
"""

import csv
import glob
import json
import math
import os
import statistics
import subprocess
import sys

import numpy as np
from scipy.optimize import least_squares

import analysis as an  # noqa: E402  (the caller: units, chain, the 1-D layers, the brackets)

chain = an.chain
D, V = an.D, an.V
FIT_POINTS = 401      # nodes of the 1-D layers inside the fits (u_s within 1e-4 of 4001 nodes at these states)
TABLE_POINTS = 1001
SEARCH = (0.5, 80.0)  # h_stop searched in [0.5, 80] d
I_W_RANGE = (1e-4, 0.1)


def stopping(consts, A, excess, Iw, ratio, angles, points=FIT_POINTS, tolerance=1e-3, rho=1450.0):
    """h_stop (saddle-node) and h_start [d] at the angles (layerFlowProfile stopping --weakening)."""
    return an.saddle_node_stopping(consts, ratio, angles,
                                   ["--amplitude", A, "--weakening", excess, "--weakening-inertial-number", Iw],
                                   points, tolerance, rho, SEARCH)


def layer(consts, rho, ratio, height, angle, A, excess, Iw, points=FIT_POINTS):
    """The 1-D layer with the weakening: z [m], u [m/s], surface velocity (nan if the solve fails)."""
    try:
        rows, _, _ = layer_rows(consts, rho, ratio, height, angle, A, excess, Iw, points)
    except subprocess.CalledProcessError:
        return dict(z=[], u=[], surface=float("nan"), Imid=float("nan"), gRatio=[])
    mid = rows[len(rows) // 2]
    return dict(z=[r["z"] for r in rows], u=[r["u"] for r in rows], surface=rows[-1]["u"], Imid=mid["I"],
                gRatio=[r["g"] / r["gLoc"] if r["gLoc"] > 0 else float("nan") for r in rows])


def layer_rows(consts, rho, ratio, height, angle, A, excess, Iw, points):
    return chain.layer_flow(an.BIN, consts, "--rho", rho, "--gravity", chain.G, "--height", height * D,
                                  "--points", points, "--normal-stress-ratio", ratio, "non-local-chute",
                                  "--angle", angle, "--amplitude", A, "--weakening", excess,
                                  "--weakening-inertial-number", Iw)


def unpack(x):
    return x[0], x[1], math.exp(x[2])


def residuals(consts, ratio, closed, inputs, x, which=("h", "u"), points=FIT_POINTS):
    A, excess, Iw = unpack(x)
    theta, y, sigma = an.bracket_data(closed)
    out = []
    if "h" in which:
        h, _ = stopping(consts, A, excess, Iw, ratio, theta, points=points)
        out += [(math.log(v) - yi) / s if math.isfinite(v) else 1e2 for v, yi, s in zip(h, y, sigma)]
    if "u" in which:
        out += [(layer(consts, s["rho"], s["ratio"], s["height"], s["angle"], A, excess, Iw, points)["surface"]
                 / V / s["us"] - 1) / an.VELOCITY_SIGMA for s in inputs]
    return np.array(out)


def fit(consts, ratio, closed, inputs, which, fixedA=None):
    """Least squares in (A, Delta, ln I_w), or (Delta, ln I_w) at fixed A, from the best of a coarse grid."""
    free = [0, 1, 2] if fixedA is None else [1, 2]

    def full(p):
        x = [fixedA, 0.0, 0.0] if fixedA is not None else [0.0, 0.0, 0.0]
        for i, v in zip(free, p):
            x[i] = v
        return x

    def cost(p):
        r = residuals(consts, ratio, closed, inputs, full(p), which)
        print(f"weakening fit {'+'.join(which)}: A, Delta, I_w = {unpack(full(p))}, chi2 {np.sum(r ** 2):.1f}",
              file=sys.stderr)
        return r

    grid = [(A, e, math.log(i)) for A in ((0.3, 0.6, 0.9) if fixedA is None else (fixedA,))
            for e in (0.05, 0.15) for i in (0.001, 0.003)]
    start = min(grid, key=lambda x: float(np.sum(residuals(consts, ratio, closed, inputs, x, which) ** 2)))
    lower = np.array([0.05, 0.0, math.log(I_W_RANGE[0])])[free]
    upper = np.array([3.0, 0.5, math.log(I_W_RANGE[1])])[free]
    best = least_squares(cost, np.array(start)[free], bounds=(lower, upper), diff_step=1e-2, max_nfev=25)
    x = full(best.x)
    chi2 = float(np.sum(best.fun ** 2))
    dof = max(len(best.fun) - len(free), 1)
    cov = np.linalg.pinv(best.jac.T @ best.jac) * max(1.0, chi2 / dof)
    err = dict(zip(free, np.sqrt(np.diag(cov))))
    A, excess, Iw = unpack(x)
    atBound = [n for n, v, lo, hi in zip(np.array(["A", "Delta", "I_w"])[free], best.x, lower, upper)
               if abs(v - lo) < 1e-6 * max(1.0, abs(lo)) or abs(v - hi) < 1e-6 * max(1.0, abs(hi))]
    return dict(x=x, A=A, excess=excess, Iw=Iw, errA=err.get(0, 0.0), errExcess=err.get(1, 0.0),
                errIw=Iw * err.get(2, 0.0), chi2=chi2, dof=dof, which=which, fixedA=fixedA, atBound=atBound)


def evaluate(F, consts, ratio, closed, inputs, b):
    """Tables of a fit at TABLE_POINTS: h_stop, h_start, misfits, velocity errors."""
    theta = [a for a, _, _ in closed]
    F["hStop"], F["hStart"] = stopping(consts, F["A"], F["excess"], F["Iw"], ratio, theta, TABLE_POINTS, 1e-4)
    F["misfit"] = [an.bracket_misfit(h, lo, hi) if math.isfinite(h) else math.inf
                   for h, (_, lo, hi) in zip(F["hStop"], closed)]
    F["hStopAll"], F["hStartAll"] = stopping(consts, F["A"], F["excess"], F["Iw"], ratio, list(b), TABLE_POINTS,
                                             1e-4)
    F["us"] = [layer(consts, s["rho"], s["ratio"], s["height"], s["angle"], F["A"], F["excess"], F["Iw"],
                     TABLE_POINTS)["surface"] / V for s in inputs]
    F["uErr"] = [u / s["us"] - 1 for u, s in zip(F["us"], inputs)]
    r = residuals(consts, ratio, closed, inputs, F["x"], ("h",), TABLE_POINTS)
    F["chi2h"] = float(np.sum(r ** 2))
    F["chi2u"] = float(np.sum((np.array(F["uErr"]) / an.VELOCITY_SIGMA) ** 2))


def shear_states(chainDir, demDir):
    """Simple shear at the chain's contact law, lowest inertial numbers: the chain's sweep and the extra runs of
    dem/shear (granularShear, N = 1000, strain 4, transient 1)."""
    rows = []
    for r in csv.DictReader(open(os.path.join(chainDir, "sweep", "results.csv"))):
        rows.append(dict(source="chain sweep", phi=float(r["phi"]), gammaHat=float(r["gammaHat"]),
                         pHat=float(r["pHat"]), I=float(r["I"]), eta=float(r["eta"]), err=float(r["etaErr"]),
                         wall=float(r["wallTime"])))
    for path in sorted(glob.glob(os.path.join(demDir, "shear", "*.json"))):
        j = json.load(open(path))
        res, inp = j["results"], j["input"]
        rows.append(dict(source="dem/shear", phi=inp["phi"], gammaHat=inp["shear_rate"], pHat=res["p"]["mean"],
                         I=res["inertial_number"], eta=res["eta"]["mean"], err=res["eta"]["stderr"],
                         wall=j["metadata"]["wall_time_s"]))
    return sorted(rows, key=lambda r: r["I"])


def chute_bulk_lowest(states):
    """The lowest-I bulk bins of the chain's steady chutes: (h, theta, I, tau/p)."""
    out = []
    for c in states:
        bulk = [r for r in c["bulk"] if r["phi"] > 0.3 and r["p"] > 0]
        r = min(bulk, key=lambda r: r["I"])
        out.append((c["h"], c["angle"], r["I"], r["tau"] / r["p"]))
    return sorted(out, key=lambda t: t[2])


def curves(consts, rMean, angles, Fs, A0, heights):
    """u_s(h) [sqrt(g d)] at each angle: the old model (g = 0 base, A0) and each weakened fit (0 where the layer
    stops)."""
    out = {}
    for a in angles:
        old = [an.layer(dict(consts, _rho=1450.0), rMean, h, a, A0, points=FIT_POINTS)["surface"] / V
               for h in heights]
        new = [[layer(consts, 1450.0, rMean, h, a, F["A"], F["excess"], F["Iw"])["surface"] / V for h in heights]
               for F in Fs]
        out[a] = dict(old=old, new=new)
    return out


def run(consts, rMean, closed, b, rows, states, inputs, F0, chainDir, demDir):
    """Everything of the section: returns the results dict W."""
    W = dict(shear=shear_states(chainDir, demDir), bulk=chute_bulk_lowest(states))
    W["joint"] = fit(consts, rMean, closed, inputs, ("h", "u"))
    W["brackets"] = fit(consts, rMean, closed, inputs, ("h",))
    W["atVelocityA"] = fit(consts, rMean, closed, inputs, ("h",), fixedA=F0["Avelocity"])
    for F in (W["joint"], W["brackets"], W["atVelocityA"]):
        evaluate(F, consts, rMean, closed, inputs, b)
    # Just above h_stop: the DEM's lowest flowing layer per closed bracket, and the model's own branch.
    W["near"] = []
    for x in an.near_threshold(rows, b, rMean):
        m = []
        for F in (W["joint"], W["brackets"]):
            hs = F["hStop"][[a for a, _, _ in closed].index(x["angle"])]
            at = lambda h: layer(consts, x["rho"], rMean, h, x["angle"], F["A"], F["excess"], F["Iw"],  # noqa
                                 TABLE_POINTS)
            e = at(1.02 * hs) if math.isfinite(hs) else dict(surface=math.nan, Imid=math.nan)
            m.append(dict(hStop=hs, atDEM=at(x["height"])["surface"] / V, at102=e["surface"] / V, I102=e["Imid"]))
        x["model"] = m
        # The DEM layer's inertial number at mid-depth, from its mean shear rate u_s / h and p = phi rho_s g cos
        # theta h / 2 (in units of d, sqrt(g d), rho_s): I = (u_s / h) / sqrt(phi cos theta h / 2).
        phi = x["rho"] / chain.RHO_S
        x["Imid"] = (x["us"] / x["height"]) / math.sqrt(phi * math.cos(math.radians(x["angle"])) * x["height"] / 2)
        W["near"].append(x)
    W["angles"] = [21.0, 22.0, 24.0]
    W["heights"] = list(np.geomspace(2.0, 30.0, 40))
    W["curves"] = curves(consts, rMean, W["angles"], [W["joint"], W["brackets"], W["atVelocityA"]], F0["A"],
                         W["heights"])
    return W


def fmt_h(h):
    return f"{h:.2f}" if math.isfinite(h) else f"> {SEARCH[1]:g}"


def write(w, W, closed, b, inputs, F0, rMean, muS):
    pct = an.pct
    w("\n## A rate-weakening fluidity law near rest: an abrupt, hysteretic stop?\n")
    w("The DEM's transition is abrupt (one bisection step above h_stop its layers flow at 0.46–1.16 sqrt(g d)), the "
      "model's is continuous, for every base condition (above). A non-monotonic mu(I) (DeGiuli & Wyart, PNAS 114, "
      "9284, 2017: velocity weakening at low I from the mechanical noise of sliding contacts, absent for soft "
      "particles; Edwards, Russell, Johnson & Gray, JFM 875, 2019: a friction law with mu_start > mu_min, "
      "h_start > h_stop) makes it subcritical: the core's optional term (nonLocalFluidity.hpp (4)) "
      "etaG(I) = max(eta(I), mu_s) + Delta exp(-I / I_w) in s(g) of the fluidity equation, so that the rest "
      "state holds mu_start = mu_s + Delta while the flowing branch needs only the minimum of etaG. s(g) is then "
      "bistable; a layer at rest starts above h_start (the linear threshold at mu_s + Delta, infinite for "
      "r tan theta <= mu_s + Delta), a flowing layer stops below h_stop, the saddle-node of its branch "
      "(`layerFlowProfile stopping --weakening`: bisection in h of 1-D layers started from the local profile and "
      "relaxed along their pseudo-time dynamics, g = 0 at the base, the lowering protocol of the DEM). "
      "The local law (and OpenFOAM's) is unchanged: the term enters s(g) only.\n")
    w("**Step 1: does the DEM's mu(I) weaken at low I?** Simple shear at the chain's contact law (volume "
      "controlled, N = 1000, strain 4), lowest inertial numbers:\n")
    w("| source | phi | gammaHat | pHat | I | mu = tau/p | ± (1 s.e.) | wall [s] |")
    w("|---|---|---|---|---|---|---|---|")
    for r in W["shear"][:10]:
        w(f"| {r['source']} | {r['phi']:g} | {r['gammaHat']:g} | {r['pHat']:.2g} | {r['I']:.4f} | {r['eta']:.4f} | "
          f"{r['err']:.4f} | {r['wall']:.0f} |")
    low = [r for r in W["shear"] if r["I"] < 0.035 and r["source"] == "chain sweep"]
    extra = [r for r in W["shear"] if r["source"] == "dem/shear"]
    w(f"\nThe chain's sweep reaches I = {min(r['I'] for r in low):.4f} only at phi > phiC, i.e. at pHat = "
      f"{min(r['pHat'] for r in low):.1g}–{max(r['pHat'] for r in low):.1g} (quasi-static pressure, 100–300 times "
      "the chutes' pHat ~ 3e-5): there mu = " + ", ".join(f"{r['eta']:.3f}" for r in sorted(low, key=lambda r: r['I']))
      + " at I = " + ", ".join(f"{r['I']:.3g}" for r in sorted(low, key=lambda r: r['I'])) +
      ": no weakening larger than the standard errors (0.003–0.006); if anything mu rises by ~0.007 from I = 0.001 "
      "to 0.01. DeGiuli & Wyart find that softness removes the weakening, so these soft states do not rule it out "
      "at the chutes' stiffness. The extra runs (dem/shear, just below phiC, as hard as the chutes: pHat "
      + ", ".join(f"{r['pHat']:.1g}" for r in extra) + "): mu = "
      + ", ".join(f"{r['eta']:.3f} ± {r['err']:.3f}" for r in extra) + " at I = "
      + ", ".join(f"{r['I']:.4f}" for r in extra) + f" ({sum(r['wall'] for r in extra):.0f} s wall in all): rising "
      "with I down to I = 0.008, no weakening there (their pressure fluctuates by 2–3 times its mean: near jamming, "
      "intermittent; volume control cannot go lower at this hardness, pressure control is not in granularShear). "
      "The chutes' bulk, hard and local (g/g_loc ~ 1), gives the lowest I of the steady layers:\n")
    w("| h | theta | lowest bulk I | tau/p there |")
    w("|---|---|---|---|")
    for h, a, I, mu in W["bulk"][:4]:
        w(f"| {h} | {a} | {I:.4f} | {mu:.3f} |")
    w("\nThe law's eta(I) meets these (0.399 at I = 0.03, etaS = 0.3796 at I = 0): a weakening term must have "
      "faded by I ~ 0.02, so I_w <~ 0.005 (Delta exp(-0.02/I_w) < 0.005 for Delta <= 0.3). The DEM data do not "
      "show the weakening and cannot calibrate Delta and I_w; they are fitted to the chutes below, and the fit is "
      "checked against this bound.\n")
    w("**Step 3: one set of constants?** mu_s = etaS, r = %.3f, g = 0 at the base. Fits by least squares in "
      "(A, Delta, ln I_w) as the robin joint fit (brackets: ln h, sigma of the bracket; velocities: relative "
      "error, sigma 5 %%), layers of %d nodes in the fits and %d in the tables, h_stop searched in %g–%g d.\n"
      % (rMean, FIT_POINTS, TABLE_POINTS, SEARCH[0], SEARCH[1]))
    w("| fit | A | Delta | I_w | mu_start = mu_s + Delta | chi^2 brackets + velocities | h_stop: worst misfit, "
      "within 10 % | u_s: r.m.s., worst, within 5 % |")
    w("|---|---|---|---|---|---|---|---|")
    names = dict(joint="(A, Delta, I_w) to brackets + velocities", brackets="(A, Delta, I_w) to the brackets alone",
                 atVelocityA=f"(Delta, I_w) to the brackets at A = {F0['Avelocity']:.3f} (the velocities' A)")
    for key in ("joint", "brackets", "atVelocityA"):
        F = W[key]
        worst = max(F["misfit"], key=abs)
        bound = f" (at the bound of {', '.join(F['atBound'])})" if F["atBound"] else ""
        w(f"| {names[key]}{bound} | {F['A']:.3f} ± {F['errA']:.3f} | {F['excess']:.3f} ± {F['errExcess']:.3f} | "
          f"{F['Iw']:.2g} ± {F['errIw']:.1g} | {muS + F['excess']:.3f} | "
          f"{F['chi2h']:.1f} + {F['chi2u']:.1f} | {pct(worst) if math.isfinite(worst) else 'no h_stop'}, "
          f"{sum(abs(m) <= an.GOAL_H for m in F['misfit'])} of {len(closed)} | "
          f"{100 * math.sqrt(statistics.mean(e * e for e in F['uErr'])):.1f} %, {pct(max(F['uErr'], key=abs))}, "
          f"{sum(abs(e) <= an.GOAL_U for e in F['uErr'])} of {len(inputs)} |")
    w("\n| theta | DEM h_stop bracket [d] | " + " | ".join(
        f"{k}: h_stop (misfit), h_start [d]" for k in ("joint", "brackets", "A of the velocities")) + " |")
    w("|---|---|---|---|---|")
    for i, (a, lo, hi) in enumerate(closed):
        w(f"| {a:g} | {lo:.2f}–{hi:.2f} | " + " | ".join(
            f"{fmt_h(W[k]['hStop'][i])} ({pct(W[k]['misfit'][i]) if math.isfinite(W[k]['misfit'][i]) else '—'}), "
            f"{fmt_h(W[k]['hStart'][i]) if math.isfinite(W[k]['hStart'][i]) else 'never'}"
            for k in ("joint", "brackets", "atVelocityA")) + " |")
    open_ = [a for a in b if a not in [c[0] for c in closed]]
    if open_:
        w("\nAt the open brackets (DEM flows at 4.2 d): " + "; ".join(
            f"{a:g}°: h_stop {fmt_h(W['joint']['hStopAll'][list(b).index(a)])} d (joint), "
            f"{fmt_h(W['brackets']['hStopAll'][list(b).index(a)])} d (brackets)" for a in open_) + ".\n")
    w("\n| h | theta | DEM u_s | joint: u_s (error) | brackets alone: u_s (error) | A of the velocities: u_s (error) |")
    w("|---|---|---|---|---|---|")
    for i, s in enumerate(inputs):
        w(f"| {s['h']} | {s['angle']} | {s['us']:.3g} | " + " | ".join(
            f"{W[k]['us'][i]:.3g} ({pct(W[k]['uErr'][i])})" for k in ("joint", "brackets", "atVelocityA")) + " |")
    w("\n**Abrupt?** The DEM's lowest flowing layer per closed bracket against the weakened 1-D layers at the "
      "same height and angle, and the model's own branch 2 % above its h_stop [sqrt(g d)]:\n")
    w("| theta | flowing DEM layer h [d] | DEM u_s | DEM I at mid-depth (u_s/h) | joint: h_stop, u_s at the DEM's "
      "h, at 1.02 h_stop (I at mid-depth) | brackets alone: h_stop, u_s at the DEM's h, at 1.02 h_stop (I) |")
    w("|---|---|---|---|---|---|")
    for x in W["near"]:
        w(f"| {x['angle']:g} | {x['height']:.2f} | {x['us']:.3g} | {x['Imid']:.3f} | " + " | ".join(
            f"{fmt_h(m['hStop'])}, {m['atDEM']:.3g}, {m['at102']:.3g} ({m['I102']:.3f})" for m in x["model"]) + " |")
    w("\nDEM I at mid-depth: (u_s / h) / sqrt(phi cos theta h / 2) in units of d, sqrt(g d) and rho_s (the mean "
      "shear rate at the mid-depth pressure); the model's is its own node at z = h/2.\n")
    J, B = W["joint"], W["brackets"]
    okH = all(abs(m) <= an.GOAL_H for m in J["misfit"])
    okU = all(abs(e) <= an.GOAL_U for e in J["uErr"])
    rmsJ = 100 * math.sqrt(statistics.mean(e * e for e in J["uErr"]))
    rmsB = 100 * math.sqrt(statistics.mean(e * e for e in B["uErr"]))
    fade = J["excess"] * math.exp(-0.02 / J["Iw"])
    w(f"\nThe joint fit's weakening at I = 0.02 (the chutes' lowest bulk I): Delta exp(-0.02/I_w) = {fade:.2g}.\n")
    if okH and okU:
        w(f"**Answer: one set meets both goals**: A = {J['A']:.3f}, Delta = {J['excess']:.3f}, "
          f"I_w = {J['Iw']:.2g}.\n")
    else:
        w(f"**Answer: the weakening makes the stop hysteretic (h_start > h_stop, a saddle-node), but one set of "
          f"constants still does not meet both goals, and at the fitted constants the stop is not abrupt at the "
          f"DEM's speeds.** Fitted jointly: h_stop within 10 % at {sum(abs(m) <= an.GOAL_H for m in J['misfit'])} "
          f"of {len(closed)} brackets, surface velocities {rmsJ:.0f} % r.m.s. off ({sum(abs(e) <= an.GOAL_U for e in J['uErr'])} "
          f"of {len(inputs)} within 5 %). Fitted to the brackets alone it reaches {sum(abs(m) <= an.GOAL_H for m in B['misfit'])} "
          f"of {len(closed)} brackets (A = {B['A']:.2f}), with velocities {rmsB:.0f} % r.m.s. off; at the velocities' "
          f"A = {F0['Avelocity']:.3f} no (Delta, I_w) brings h_stop near the brackets "
          f"({sum(abs(m) <= an.GOAL_H for m in W['atVelocityA']['misfit'])} of {len(closed)}). Why: the weakening "
          "sets where h_stop diverges (near the angle where the flowing and the resting state of s(g) exchange "
          "stability) and makes the branch end at a finite speed, but away from that angle the saddle-node height "
          "is a few boundary-layer thicknesses A d / sqrt(mu_s + Delta - mu) at the base: the 5–10 d of the DEM at "
          "22–24° still need A ~ 0.8–1, and that A slows the thin flowing layers as before (the weakening itself "
          "barely changes them: it has faded at their I). The model's one length does both jobs; the DEM's "
          "stopping length (5–20 d) and its flowing bulk's (2–3 d) differ. Nor is the fitted stop abrupt: 2 % above "
          f"its h_stop the joint fit's layers flow at {min(x['model'][0]['at102'] for x in W['near']):.2g}–"
          f"{max(x['model'][0]['at102'] for x in W['near']):.2g} sqrt(g d), the DEM's lowest flowing layers at "
          f"{min(x['us'] for x in W['near']):.2f}–{max(x['us'] for x in W['near']):.2f}. The branch ends where the "
          "weakening acts, I ~ I_w (the table: I at mid-depth "
          f"{min(x['model'][0]['I102'] for x in W['near']):.3f}–{max(x['model'][0]['I102'] for x in W['near']):.3f}), "
          "whereas the DEM's lowest flowing layers shear at I ~ "
          f"{min(x['Imid'] for x in W['near']):.2f}–{max(x['Imid'] for x in W['near']):.2f}, larger the thinner the "
          "layer (Pouliquen's u = beta sqrt(g h_stop) at h_stop means I ~ beta d / h_stop), while the DEM's 20 d "
          "layer at 21° flows steadily with a bulk at I = 0.02–0.03 and the local mu(I) of the law. A weakening "
          "of mu(I) large enough to end thin layers at I ~ 0.07 would stop that layer too and contradict its "
          "bulk mu(I): the stop is not a local property of mu(I), and a term of s(g) in I alone cannot make it "
          "abrupt at the DEM's speeds. What would: a stopping criterion that scales with the layer (e.g. a "
          "weakening in the fluidity's own length, g d / sqrt(p / rho_s) against d / h), not tried here.\n")
    w("![u_s against h: DEM, the g = 0 model, the weakened model](weakening.png)\n")


def plot(W, rows, states, here, F0):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(W["angles"]), figsize=(5 * len(W["angles"]), 4.5))
    for ax, a in zip(axes, W["angles"]):
        dem = an.plot_dem_layers(ax, rows, states, a)
        C = W["curves"][a]
        ax.plot(W["heights"], C["old"], "b-", label=f"g = 0 base, A = {F0['A']:.2f} (h_stop fit)")
        for u, F, style, name in zip(C["new"], (W["joint"], W["brackets"], W["atVelocityA"]), ("m-", "c--", "y:"),
                                     ("joint", "brackets", "A of the velocities")):
            ax.plot(W["heights"], u, style, label=f"weakened: A = {F['A']:.2f}, Delta = {F['excess']:.3f}, "
                                                  f"I_w = {F['Iw']:.2g} ({name})")
        ax.set_ylim(-0.1, 1.6 * max(dem))
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(here, "weakening.png"), dpi=100)
    plt.close(fig)
