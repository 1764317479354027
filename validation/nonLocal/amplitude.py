"""A flow-dependent cooperativity amplitude: a short length in the flowing bulk, a long one at rest, tested in 1-D
(called by analysis.py; a section of results.md and amplitude.png).

The core's optional diffusion ((5) of nonLocalFluidity.hpp): div(D(g) grad g), D = d^2 (A^2 + (A_rest^2 - A^2)
exp(-I_g / I_A)), I_g = mu g d sqrt(rho_s / p) the inertial number the fluidity carries. h_stop is the saddle-node
of the flowing branch (layerFlowProfile stopping --resting-amplitude: bisection in h of 1-D layers started from
the local profile, the lowering protocol), h_start the linear threshold of the rest state at A_rest. Fitted:
(A, A_rest, I_A) jointly to the closed brackets and the chain's 8 steady surface velocities (as the robin and
weakening joint fits), once at mu_s = etaS of the chain's fit and once with mu_s free (etaS of the law itself:
the local law changes with it). Model numbers come from layerFlowProfile, never from here.

Its variant by stress (--amplitude-stress sigma_A: exp(-I_g p / sigma_A) in place of exp(-I_g / I_A), a local form
of the Froude stop of froude.py), fitted the same way in (ln A, ln(A_rest / A), ln(sigma_A / (rho_s g d))) with
mu_s = etaS, without and with the DEM's h_start.
"""

import math
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from scipy.optimize import least_squares

import analysis as an  # noqa: E402  (the caller: units, chain, the 1-D layers, the brackets)

chain = an.chain
D, V = an.D, an.V
FIT_POINTS = 401
TABLE_POINTS = 1001
SEARCH = (0.5, 80.0)  # h_stop searched in [0.5, 80] d


STRESS_UNIT = chain.RHO_S * chain.G * D  # rho_s g d [Pa]: sigma_A of the fits in this unit


def flow_options(flow):
    """layerFlowProfile's options of the flow-dependent amplitude flow = (A_rest, I_A[, sigma_A [Pa]]) (sigma_A > 0:
    by stress); none for None."""
    if flow is None:
        return []
    resting, IA, stress = (tuple(flow) + (0.0,))[:3]
    return (["--resting-amplitude", resting, "--amplitude-inertial-number", IA]
            + (["--amplitude-stress", stress] if stress > 0 else []))


def options(A, resting, IA, stress=0.0):
    """layerFlowProfile's options of A and the flow-dependent amplitude; stress: sigma_A [Pa] (0: by I_A)."""
    return ["--amplitude", A] + flow_options((resting, IA, stress))


def stopping(consts, A, resting, IA, ratio, angles, points=FIT_POINTS, tolerance=1e-3, rho=1450.0, stress=0.0):
    """h_stop (saddle-node) and h_start [d] at the angles."""
    return an.saddle_node_stopping(consts, ratio, angles, options(A, resting, IA, stress), points, tolerance, rho,
                                   SEARCH)


def model_stopping(consts, A, flow, ratio, angles, points=TABLE_POINTS, tolerance=1e-3):
    """h_stop [d] at the angles of any of the non-local models: the closed form at a constant A (flow None),
    the saddle-node of the flow-dependent amplitude (flow = (A_rest, I_A[, sigma_A [Pa]])); the local law (A = 0)
    has none (0)."""
    if A == 0:
        return [0.0 for _ in angles]
    if flow is None:
        return an.stopping(consts, A, ratio, angles=list(angles))[0]
    return stopping(consts, A, flow[0], flow[1], ratio, list(angles), points=points, tolerance=tolerance,
                    stress=flow[2] if len(flow) > 2 else 0.0)[0]


def surface(consts, rho, ratio, height, angle, A, resting, IA, points=FIT_POINTS, stress=0.0):
    """The 1-D layer's surface velocity [sqrt(g d)] (nan if the solve fails)."""
    try:
        rows, _, _ = chain.layer_flow(an.BIN, consts, "--rho", rho, "--gravity", chain.G, "--height", height * D,
                                      "--points", points, "--normal-stress-ratio", ratio, "non-local-chute",
                                      "--angle", angle, *options(A, resting, IA, stress))
    except subprocess.CalledProcessError:
        return float("nan")
    return rows[-1]["u"] / V


def unpack(x, consts, byStress=False):
    """(ln A, ln(A_rest / A), ln I_A or ln(sigma_A / (rho_s g d))[, mu_s]) -> A, A_rest, I_A, sigma_A [Pa] (0: by
    I_A; I_A 1 where by stress), the constants (etaS = mu_s where free)."""
    A = math.exp(x[0])
    IA, stress = (1.0, math.exp(x[2]) * STRESS_UNIT) if byStress else (math.exp(x[2]), 0.0)
    return A, A * math.exp(x[1]), IA, stress, (dict(consts, etaS=x[3]) if len(x) > 3 else consts)


def residuals(consts, ratio, closed, inputs, x, points=FIT_POINTS, starts=(), byStress=False):
    """Brackets of h_stop, steady surface velocities and (starts) brackets of h_start, each weighted as in
    the joint fits."""
    A, resting, IA, stress, c = unpack(x, consts, byStress)
    theta, y, sigma = an.bracket_data(closed)
    startTheta, startY, startSigma = an.bracket_data(starts) if starts else ([], [], [])
    # The layers are independent processes: as many at once as there are CPUs (the numbers do not change).
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        stops = [pool.submit(stopping, c, A, resting, IA, ratio, [a], points=points, stress=stress)
                 for a in list(theta) + list(startTheta)]
        surfaces = [pool.submit(surface, c, s["rho"], s["ratio"], s["height"], s["angle"], A, resting, IA, points,
                                stress) for s in inputs]
        h, hStart = ([f.result()[k][0] for f in stops] for k in (0, 1))
        us = [f.result() for f in surfaces]
    out = [(math.log(v) - yi) / s if math.isfinite(v) else 1e2 for v, yi, s in zip(h, y, sigma)]
    out += [(math.log(v) - yi) / s if math.isfinite(v) else 1e2
            for v, yi, s in zip(hStart[len(theta):], startY, startSigma)]
    out += [(u / s["us"] - 1) / an.VELOCITY_SIGMA if math.isfinite(u) else 1e2 for u, s in zip(us, inputs)]
    return np.array(out)


def fit(consts, ratio, closed, inputs, muSFree, starts=(), byStress=False):
    """Least squares from the best of a coarse grid; errors 1 sigma from the Jacobian, scaled by sqrt(chi^2/dof).
    starts: closed h_start brackets (theta, lo, hi) fitted as well; byStress: sigma_A in place of I_A."""
    # with h_start a short resting length and a large I_A are in reach too
    rests, IAs = ((1.5, 2.0, 4.0), (5e-4, 2e-3, 1e-2)) if starts else ((2.0, 4.0), (5e-4, 2e-3))
    As = (0.25, 0.35)
    if byStress:  # third parameter: sigma_A / (rho_s g d)
        As, rests, IAs = (0.1, 0.27), (1.5, 2.5, 4.0), (1e-3, 3e-3, 1e-2)
    grid = [(math.log(A), math.log(Ar / A), math.log(IA)) + ((consts["etaS"],) if muSFree else ())
            for A in As for Ar in rests for IA in IAs]
    maxNfev = 40
    # The worst case of evaluations: the grid, then max_nfev steps of least_squares, each with a forward-difference
    # Jacobian of one evaluation per parameter (not counted in its max_nfev). The ETA scales the mean so far.
    worst, began, count = len(grid) + maxNfev * (1 + len(grid[0])), time.time(), [0]

    def cost(x):
        r = residuals(consts, ratio, closed, inputs, x, starts=starts, byStress=byStress)
        A, resting, IA, stress, c = unpack(x, consts, byStress)
        count[0] += 1
        eta = (time.time() - began) / count[0] * (worst - count[0])
        print(f"amplitude fit: A, A_rest, I_A, sigma_A [Pa], mu_s = {A:.4f}, {resting:.4f}, {IA:.3e}, "
              f"{stress:.4g}, {c['etaS']:.4f}, chi2 {np.sum(r ** 2):.1f}; evaluation {count[0]} of <= {worst}, "
              f"worst-case ETA {eta / 60:.0f} min", file=sys.stderr, flush=True)
        return r

    start = min(grid, key=lambda x: float(np.sum(cost(x) ** 2)))
    third = (math.log(1e-5), math.log(1.0)) if byStress else (math.log(1e-5), math.log(0.1))
    lower = [math.log(0.05), 0.0, third[0]] + ([0.33] if muSFree else [])
    upper = [math.log(3.0), math.log(40.0), third[1]] + ([0.40] if muSFree else [])
    best = least_squares(cost, np.array(start), bounds=(lower, upper), diff_step=1e-2, max_nfev=maxNfev)
    chi2 = float(np.sum(best.fun ** 2))
    dof = max(len(best.fun) - len(best.x), 1)
    cov = np.linalg.pinv(best.jac.T @ best.jac) * max(1.0, chi2 / dof)
    err = np.sqrt(np.diag(cov))
    A, resting, IA, stress, c = unpack(best.x, consts, byStress)
    atBound = [n for n, v, lo, hi in zip(["A", "A_rest / A", "sigma_A" if byStress else "I_A", "mu_s"], best.x,
                                          lower, upper)
               if abs(v - lo) < 1e-6 * max(1.0, abs(lo)) or abs(v - hi) < 1e-6 * max(1.0, abs(hi))]
    # Errors: A, I_A relative (ln), A_rest from ln A_rest = x0 + x1 with the covariance of both.
    errRest = resting * math.sqrt(max(cov[0, 0] + cov[1, 1] + 2 * cov[0, 1], 0.0))
    return dict(x=best.x, A=A, resting=resting, IA=IA, stress=stress, muS=c["etaS"], consts=c, errA=A * err[0],
                errRest=errRest, errIA=IA * err[2], errStress=stress * err[2], errMuS=err[3] if muSFree else 0.0,
                chi2=chi2, dof=dof, muSFree=muSFree, atBound=atBound, starts=list(starts), byStress=byStress)


def evaluate(F, ratio, closed, inputs, b, near):
    theta = [a for a, _, _ in closed]
    c = F["consts"]
    F["angles"] = list(b)
    F["hStopAll"], F["hStartAll"] = stopping(c, F["A"], F["resting"], F["IA"], ratio, list(b), TABLE_POINTS, 1e-4,
                                             stress=F["stress"])
    F["hStop"] = [F["hStopAll"][list(b).index(a)] for a in theta]
    F["misfit"] = [an.bracket_misfit(h, lo, hi) if math.isfinite(h) else math.inf
                   for h, (_, lo, hi) in zip(F["hStop"], closed)]
    F["open"] = [(a, F["hStopAll"][list(b).index(a)], x["flow"]) for a, x in b.items() if x["stop"] is None]
    F["us"] = [surface(c, s["rho"], s["ratio"], s["height"], s["angle"], F["A"], F["resting"], F["IA"], TABLE_POINTS,
                       F["stress"]) for s in inputs]
    F["uErr"] = [u / s["us"] - 1 for u, s in zip(F["us"], inputs)]
    # The local law at these constants (it changes with mu_s).
    F["localErr"] = [an.layer(dict(c, _rho=s["rho"]), s["ratio"], s["height"], s["angle"], 0.0)["surface"] / V
                     / s["us"] - 1 for s in inputs]
    F["near"] = []
    for x in near:
        hs = F["hStop"][theta.index(x["angle"])]
        F["near"].append(dict(hStop=hs, atDEM=surface(c, x["rho"], ratio, x["height"], x["angle"], F["A"],
                                                      F["resting"], F["IA"], TABLE_POINTS, F["stress"]),
                              at102=surface(c, x["rho"], ratio, 1.02 * hs, x["angle"], F["A"], F["resting"],
                                            F["IA"], TABLE_POINTS, F["stress"]) if math.isfinite(hs) else math.nan))


def rms(v):
    return math.sqrt(sum(e * e for e in v) / len(v))


def run(consts, rMean, closed, b, rows, inputs, starts=()):
    """The two joint fits (mu_s = etaS, mu_s free); with starts (closed h_start brackets of the DEM's layers
    at rest) a third, mu_s = etaS, fitted to them as well."""
    near = an.near_threshold(rows, b, rMean)
    M = dict(near=near, fits=[fit(consts, rMean, closed, inputs, free) for free in (False, True)])
    if starts:
        M["fits"].append(fit(consts, rMean, closed, inputs, False, starts))
    # by stress: mu_s = etaS, without and with h_start
    M["stressFits"] = [fit(consts, rMean, closed, inputs, False, s, byStress=True) for s in [()] + ([starts] if starts
                                                                                                    else [])]
    for F in M["fits"] + M["stressFits"]:
        evaluate(F, rMean, closed, inputs, b, near)
    return M


def name(F):
    if F.get("byStress"):
        return "by stress (A, A_rest, sigma_A), mu_s = etaS" + (", with h_start" if F.get("starts") else "")
    if F.get("starts"):
        return "(A, A_rest, I_A), mu_s = etaS, with h_start"
    return "(A, A_rest, I_A, mu_s)" if F["muSFree"] else "(A, A_rest, I_A), mu_s = etaS"


def third(F, withError=True):
    """The fit's transition constant (and its error): I_A, or sigma_A in rho_s g d."""
    value, error = ((F["stress"] / STRESS_UNIT, F["errStress"] / STRESS_UNIT) if F.get("byStress") else
                    (F["IA"], F["errIA"]))
    return f"{value:.2e}" + (f" ± {error:.1e}" if withError else "")


def tables(w, fits, near, closed, inputs):
    """The fits' constants and goals, h_stop and h_start at the brackets, u_s at the chain's states, the stop."""
    pct = an.pct
    w("| fit | A | A_rest | I_A or sigma_A / (rho_s g d) | mu_s | chi^2 brackets + velocities | "
      "h_stop: worst misfit, within 10 % | u_s: r.m.s., worst, within 5 % | local law at this mu_s: u_s r.m.s. |")
    w("|---|---|---|---|---|---|---|---|---|")
    for F in fits:
        chi2h = sum(((math.log(h) - y) / s) ** 2 for h, y, s in zip(F["hStop"], *an.bracket_data(closed)[1:]))
        chi2u = sum((e / an.VELOCITY_SIGMA) ** 2 for e in F["uErr"])
        worstH = max(F["misfit"], key=abs)
        worstU = max(F["uErr"], key=abs)
        mu = f"{F['muS']:.4f} ± {F['errMuS']:.4f}" if F["muSFree"] else f"{F['muS']:.4f} (etaS)"
        w(f"| {name(F)} | {F['A']:.3f} ± {F['errA']:.3f} | {F['resting']:.2f} ± {F['errRest']:.2f} | "
          f"{third(F)} | {mu} | {chi2h:.1f} + {chi2u:.1f} | {pct(worstH)}, "
          f"{sum(abs(m) <= an.GOAL_H for m in F['misfit'])} of {len(F['misfit'])} | {100 * rms(F['uErr']):.1f} %, "
          f"{pct(worstU)}, {sum(abs(e) <= an.GOAL_U for e in F['uErr'])} of {len(F['uErr'])} | "
          f"{100 * rms(F['localErr']):.1f} % |")
    bound = [f"{name(F)}: {', '.join(F['atBound'])}" for F in fits if F["atBound"]]
    if bound:
        w("\nAt a bound of the search: " + "; ".join(bound) + ".\n")
    w("")
    w("| theta | DEM h_stop bracket [d] | " + " | ".join(f"{name(F)}: h_stop (misfit), h_start [d]"
                                                   for F in fits) + " |")
    w("|---|---|" + "---|" * len(fits))
    for k, (a, lo, hi) in enumerate(closed):
        w(f"| {a:g} | {lo:.2f}–{hi:.2f} | " + " | ".join(
            f"{F['hStop'][k]:.2f} ({pct(F['misfit'][k])}), {F['hStartAll'][F['angles'].index(a)]:.2f}"
            for F in fits) + " |")
    for F in fits:
        w(f"\n{name(F)} at the open brackets (the DEM flows at " + ", ".join(
            f"{a:g}°: {hi:.2f} d" for a, _, hi in F["open"]) + "): h_stop " + ", ".join(
            f"{h:.2f} d" for _, h, _ in F["open"]) + ".")
    w("")
    w("| h | theta | DEM u_s | " + " | ".join(f"{name(F)}: u_s (error)" for F in fits) + " |")
    w("|---|---|---|" + "---|" * len(fits))
    for k, s in enumerate(inputs):
        w(f"| {s['h']} | {s['angle']} | {s['us']:.3g} | " + " | ".join(
            f"{F['us'][k]:.3g} ({pct(F['uErr'][k])})" for F in fits) + " |")
    w("\n**Abrupt?** The DEM's lowest flowing layer per closed bracket against the model at the same height and "
      "angle, and the model's own branch 2 % above its h_stop [sqrt(g d)]:\n")
    w("| theta | flowing DEM layer h [d] | DEM u_s | " + " | ".join(
        f"{name(F)}: h_stop, u_s at the DEM's h, at 1.02 h_stop" for F in fits) + " |")
    w("|---|---|---|" + "---|" * len(fits))
    for k, x in enumerate(near):
        w(f"| {x['angle']:g} | {x['height']:.2f} | {x['us']:.3g} | " + " | ".join(
            f"{F['near'][k]['hStop']:.2f}, {F['near'][k]['atDEM']:.3g}, {F['near'][k]['at102']:.3g}"
            for F in fits) + " |")


def write(w, M, closed, inputs, rMean, etaS, etaSErr, others):
    w("\n## A flow-dependent cooperativity amplitude: a short length in flow, a long one at rest?\n")
    w("The DEM's lowest flowing layers keep a finite fraction of the speeds of the laws that fit its flowing states "
      "(above), and those states want A ~ 0.27 while its stops want A ~ 1.2: the cooperativity length seems to "
      "depend on the state of flow. The core's optional diffusion (nonLocalFluidity.hpp (5)) div(D(g) grad g), "
      "D = d^2 (A^2 + (A_rest^2 - A^2) exp(-I_g / I_A)), I_g = mu g d sqrt(rho_s / p) the inertial number the "
      "fluidity carries, puts A_rest at rest and A in fast flow. The rest state's threshold is the closed form at "
      "A_rest (h_start); the flowing branch, whose base layer (g = 0 at the base) carries the long length and whose "
      "bulk the short one, ends at a saddle-node below it (h_stop: `layerFlowProfile stopping --resting-amplitude`, "
      "bisection of 1-D layers started from the local profile, the lowering protocol). In the divergence form the "
      "falling D also adds D'(g) |grad g|^2 <= 0, a sink of fluidity where g varies steeply, at the base.\n")
    w("Fits by least squares in (ln A, ln(A_rest / A) >= 0, ln I_A[, mu_s]) to the 6 closed brackets and the 8 "
      "steady surface velocities (weights as the robin and weakening joint fits), r = %.3f, g = 0 at the base, "
      "layers of %d nodes in the fits and %d in the tables. mu_s free means etaS of the law itself: the local law "
      "changes with it (its surface-velocity errors at that etaS: column 'local law').\n"
      % (rMean, FIT_POINTS, TABLE_POINTS))
    tables(w, M["fits"], M["near"], closed, inputs)
    for F in M["fits"]:
        meets = all(abs(m) <= an.GOAL_H for m in F["misfit"]) and all(abs(e) <= an.GOAL_U for e in F["uErr"])
        F["meets"] = meets
    best = next(F for F in M["fits"] if F["muSFree"])
    fixed = M["fits"][0]
    toDEM = [F["near"][k]["at102"] / x["us"] for F in (best,) for k, x in enumerate(M["near"])]
    verdict = ("**Answer: the flow-dependent amplitude meets both goals** (" + name(best) + ")." if best["meets"] else
               "**Answer: closer than any constant-amplitude family above, but not within the goals.**")
    w(f"\n{verdict} With mu_s = etaS ({etaS:.4f} ± {etaSErr:.4f}, the chain's simple-shear fit) the joint fit "
      f"reaches h_stop within 10 % at {sum(abs(m) <= an.GOAL_H for m in fixed['misfit'])} of {len(closed)} "
      f"brackets with surface velocities {100 * rms(fixed['uErr']):.0f} % r.m.s. off (the constant A: "
      f"{100 * others['constant']:.1f} %; the robin base {100 * others['robin']:.0f} %; the weakening "
      f"{100 * others['weakening']:.0f} %). With mu_s free it reaches "
      f"{sum(abs(m) <= an.GOAL_H for m in best['misfit'])} of {len(closed)} brackets and "
      f"{100 * rms(best['uErr']):.0f} % r.m.s. ({sum(abs(e) <= an.GOAL_U for e in best['uErr'])} of "
      f"{len(inputs)} states within 5 %), at mu_s = {best['muS']:.4f}, "
      f"{abs(best['muS'] - etaS) / etaSErr:.0f} standard errors from the simple-shear etaS: the local law itself "
      f"moves (alone it is {100 * rms(best['localErr']):.0f} % r.m.s. off there, against {100 * rms(fixed['localErr']):.1f} % at etaS), so that "
      "fit is a recalibration of the yield ratio against chutes, not a prediction from simple shear. The stop is "
      f"abrupter than the weakening's: 2 % above h_stop its layers flow at {min(toDEM):.2f}–{max(toDEM):.2f} of "
      "the DEM's lowest flowing layers (one bisection step, 15 %, above the DEM's h_stop). "
      + ("The mu_s-free fit's h_start (from rest) is " if M.get("starts") else
         "What the model predicts and the DEM campaign has not measured: h_start (from rest) ") +
      f"{min(h / s for h, s in zip(best['hStartAll'], best['hStopAll']) if math.isfinite(h) and math.isfinite(s)):.1f}"
      f"–{max(h / s for h, s in zip(best['hStartAll'], best['hStopAll']) if math.isfinite(h) and math.isfinite(s)):.1f}"
      " times h_stop (Pouliquen 1999 measured 1.2–2 for glass beads): "
      + ("the DEM's, measured below, is 1.0–1.3. " if M.get("starts") else "a DEM trial from rest would test it. ") +
      "The OpenFOAM model has the option too (nonLocal { restingAmplitude; amplitudeInertialNumber; }: its "
      "flowing layer within 1 % of the 1-D reference on 32 cells, tests/openfoam/nonLocalChute.sh dependent); its deposits "
      "at the mu_s = etaS fit: [deposit](deposit/results.md).\n")
    if M.get("starts"):
        write_start(w, M)
    write_stress(w, M, closed, inputs)
    w("![u_s against h: DEM and the flow-dependent amplitude](amplitude.png)\n")


def write_stress(w, M, closed, inputs):
    """The amplitude by stress: a local form of the Froude stop."""
    fits = M["stressFits"]
    w("\n## The amplitude by stress: a local Froude number\n")
    w("At one angle the fluidity's I is nearly the same in a thin layer and a thick one (mu sets it), so the "
      "amplitude above cannot tell a layer near its h_stop from one far above it. The layers stop at a Froude "
      "number (next section: u/sqrt(g h) ~ I h/d in a Bagnold layer), and in a layer h ~ p/(rho g): the core's "
      "variant by stress (`--amplitude-stress` sigma_A; the OpenFOAM model's `amplitudeStress`) puts x = I_g p / "
      "sigma_A = mu g d sqrt(rho_s p) / sigma_A in place of I_g / I_A, a local Froude number: a thin or slow layer "
      "carries the long length, a thick fast one the short. Fitted as above, in (ln A, ln(A_rest / A), "
      "ln(sigma_A / (rho_s g d))) with mu_s = etaS (rho_s g d = %.4g Pa here); its held-out test: "
      "[thinLayers](thinLayers/results.md).\n" % STRESS_UNIT)
    tables(w, fits, M["near"], closed, inputs)
    F = fits[0]
    fixed = M["fits"][0]
    w(f"\n**Answer.** By stress, with mu_s = etaS, the joint fit reaches h_stop within 10 % at "
      f"{sum(abs(m) <= an.GOAL_H for m in F['misfit'])} of {len(closed)} brackets with the chain's surface "
      f"velocities {100 * rms(F['uErr']):.1f} % r.m.s. off ({sum(abs(e) <= an.GOAL_U for e in F['uErr'])} of "
      f"{len(inputs)} within 5 %), against {sum(abs(m) <= an.GOAL_H for m in fixed['misfit'])} of {len(closed)} and "
      f"{100 * rms(fixed['uErr']):.1f} % by I_A at the same mu_s: a continuum law (local: p, mu and the fluidity at each point) that "
      "carries both the stops and the flows about as well as the layer-scale Froude stop below. Its constants are "
      "strongly correlated (the errors above): the data fix a combination of them, not each. At the open brackets: "
      + "; ".join(f"at {a:g}° the DEM flows at {hi:.2f} d, the model's h_stop is {h:.2f} d" +
                  (" (it would stop that layer)" if h > hi else "") for a, h, hi in F["open"])
      + ". Its h_start (from rest: the closed form at A_rest) is " + ", ".join(
          f"{F['hStartAll'][F['angles'].index(a)] / F['hStopAll'][F['angles'].index(a)]:.1f}"
          for a, _, _ in closed) + " times its h_stop at " + ", ".join(f"{a:g}" for a, _, _ in closed)
      + "°" + (" (the DEM's, above: " + ", ".join(f"{r:.2f} at {a:g}°" for a, r in dem_start_ratios(M).items())
               + ")" if M.get("starts") else "") + (
          f"; fitted to the DEM's h_start as well: h_stop within 10 % at "
          f"{sum(abs(m) <= an.GOAL_H for m in fits[1]['misfit'])} of {len(closed)}, velocities "
          f"{100 * rms(fits[1]['uErr']):.1f} % r.m.s.: like the amplitude by I_A, it cannot carry the starts "
          "with the stops and the flows" if len(fits) > 1 else "") + ".\n")


def dem_start_ratios(M):
    """The DEM's h_start/h_stop between the brackets' midpoints (the raised protocol's, else the first), by angle."""
    starts = M["starts"]
    raised = next((x for k, x in starts.items() if k.startswith("raised")), next(iter(starts.values())))
    mid = lambda x: math.sqrt(x["stop"] * x["flow"])  # noqa: E731
    return {a: mid(x) / mid(M["lowered"][a]) for a, x in raised["brackets"].items()
            if x["stop"] is not None and x["flow"] is not None and M["lowered"].get(a, {}).get("stop")}


def write_start(w, M):
    """The DEM's layers at rest raised to theta (h_start brackets: hstop.py --from-rest, --raise) against the
    models' h_start."""
    pct = an.pct
    starts = M["starts"]
    fits = M["fits"] + M.get("stressFits", [])
    p = next(iter(starts.values()))["protocol"]
    w("\n**From rest: h_start.** The other protocol (`hstop.py --from-rest` / `--raise`): a layer poured at a "
      "lower angle (a fixed one, or theta - delta) settles until at rest (kinetic energy per mobile sphere below "
      f"{p['rest_energy']:g} m g d); its state is continued at theta (tangential springs from zero, as any restart "
      f"of the engine); it stays at rest if the energy stays below that for {p['rest_time']:g} sqrt(d/g), else it "
      "flows as in the lowering protocol; bisection on the same grid of heights (`dem/hstart*.csv`, "
      "`dem/hraise-*.csv`, summaries in `dem/runs-hstart/`, `dem/runs-hraise/`). A sudden raise of many degrees "
      "perturbs the packing more than a slow tilt: its h_start is a lower bound of a slow tilt's. Beside them the "
      "lowering protocol's h_stop bracket and the models' h_stop and h_start as above (the constant-amplitude law "
      "has h_start = h_stop).\n")
    w("| theta | DEM h_stop (lowered) [d] | " + " | ".join(f"DEM h_start, layer at rest {k} [d] (trials)"
                                                       for k in starts) + " | "
      + " | ".join(f"{name(F)}: h_stop, h_start [d]" for F in fits) + " |")
    w("|---|---|" + "---|" * (len(starts) + len(fits)))
    angles = sorted({a for x in starts.values() for a in x["brackets"]}, reverse=True)

    def interval(x):
        lo, hi = x["stop"], x["flow"]
        return (f"{lo:.2f}–{hi:.2f}" if lo is not None and hi is not None else
                f"> {lo:.2f}" if lo is not None else f"< {hi:.2f}" if hi is not None else "—")

    for a in angles:
        lower = M["lowered"].get(a)
        cells = [interval(lower) if lower else "—"]
        for x in starts.values():
            cells.append(f"{interval(x['brackets'][a])} ({x['brackets'][a]['trials']})" if a in x["brackets"]
                         else "—")
        for F in fits:
            k = F["angles"].index(a) if a in F["angles"] else None
            cells.append("—" if k is None else f"{F['hStopAll'][k]:.2f}, {F['hStartAll'][k]:.2f}")
        w(f"| {a:g} | " + " | ".join(cells) + " |")
    # The answer: the DEM's ratio between the midpoints, against each fit's.
    ratios = dem_start_ratios(M)
    fitRatios = {name(F): [F["hStartAll"][F["angles"].index(a)] / F["hStopAll"][F["angles"].index(a)]
                           for a in ratios] for F in fits}
    withStart = [F for F in fits if F.get("starts")]
    w("\n**Answer.** The DEM has a little hysteresis: h_start/h_stop between the brackets' midpoints "
      + ", ".join(f"{r:.2f} at {a:g}°" for a, r in ratios.items()) + " (layers raised by 2°; from 15° within one "
      "grid step of it). The fits to the stops and the velocities put it at "
      + "; ".join(f"{n}: " + ", ".join(f"{r:.2f}" for r in v) for n, v in fitRatios.items() if "h_start" not in n)
      + ".")
    for F in withStart:
        misfit = [an.bracket_misfit(F["hStartAll"][F["angles"].index(a)], lo, hi) for a, lo, hi in F["starts"]]
        w(f" Fitted to the DEM's h_start as well ({name(F)}: A = {F['A']:.3f}, A_rest = {F['resting']:.2f}, "
          f"{'sigma_A / (rho_s g d)' if F.get('byStress') else 'I_A'} = {third(F, withError=False)}) the model's "
          "h_start comes within " + ", ".join(f"{pct(m)}" for m in misfit)
          + " of the raised brackets; h_stop is then within 10 % at "
          f"{sum(abs(m) <= an.GOAL_H for m in F['misfit'])} of {len(F['misfit'])} brackets and the chain's velocities "
          f"are {100 * rms(F['uErr']):.0f} % r.m.s. off.")
    w("")


def curves(M, rMean, angles, heights):
    out = {}
    for a in angles:
        out[a] = [[surface(F["consts"], 1450.0, rMean, h, a, F["A"], F["resting"], F["IA"], stress=F["stress"])
                   for h in heights] for F in M["fits"] + M.get("stressFits", [])]
    return out


def plot(M, rows, states, here, rMean):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    angles, heights = [21.0, 22.0, 24.0], list(np.geomspace(2.0, 30.0, 40))
    C = curves(M, rMean, angles, heights)
    fig, axes = plt.subplots(1, len(angles), figsize=(5 * len(angles), 4.5))
    for ax, a in zip(axes, angles):
        dem = an.plot_dem_layers(ax, rows, states, a)
        for u, F, style in zip(C[a], M["fits"] + M.get("stressFits", []), ("m-", "c--", "y-.", "r-", "r:")):
            transition = (f"sigma_A = {F['stress'] / STRESS_UNIT:.2e} rho_s g d" if F.get("byStress") else
                          f"I_A = {F['IA']:.1e}")
            ax.plot(heights, [v if math.isfinite(v) else np.nan for v in u], style,
                    label=f"{name(F)}: A = {F['A']:.2f}, A_rest = {F['resting']:.2f}, {transition}, "
                          f"mu_s = {F['muS']:.4f}")
        ax.set_ylim(-0.1, 1.6 * max(dem))
    axes[0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(here, "amplitude.png"), dpi=100)
    plt.close(fig)
