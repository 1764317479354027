#!/usr/bin/python3
"""The non-local law against the DEM: fits and report of validation/nonLocal
(called by ./run after hstop.py).

  1. h_stop(theta) brackets from dem/hstop.csv (mass heights of the DEM layers);
  2. Pouliquen's h_stop = A_P d (tan theta2 - tan theta)/(tan theta - tan theta1)
     fitted to them (least squares in ln h, each closed bracket's midpoint with
     sigma = ln(hi/lo)/sqrt(12), the s.d. of a uniform law over the bracket);
  3. the non-local amplitude A fitted so that the 1-D model's h_stop
     (layerFlowProfile stopping: the core's closed form) meets the brackets, at
     the chain's fitted constants and r = sigma_zz/p (eta against sigma_zz);
     and A with mu_s free, as a check of the yield ratio;
  4. the chain's steady DEM chutes (validation/demToContinuum/chute/dem) against
     the 1-D local and non-local layers (layerFlowProfile non-local-chute);
  5. Pouliquen's flow rule u/sqrt(g h) = beta h/h_stop(theta) in the DEM and in
     the 1-D model;
  6. the robin base g = l_b dg/dz: (A, l_b) and (A, l_b, mu_s) fitted jointly to
     the brackets and the chain's steady surface velocities, the trade-off between
     the two at fixed l_b, and the DEM's lowest flowing layers against the model;
  7. a rate-weakening fluidity law near rest (weakening.py): (A, Delta, I_w) fitted
     likewise, h_stop as the saddle-node of the flowing branch, h_start, the abrupt stop;
  8. a flow-dependent cooperativity amplitude (amplitude.py): (A, A_rest, I_A) and with mu_s
     fitted likewise, h_stop, h_start, the abrupt stop.
Model numbers come from layerFlowProfile (the core), never from here.
"""

import csv
import glob
import json
import math
import os
import re
import statistics
import subprocess
import sys
import time

import numpy as np
from scipy.optimize import least_squares, minimize_scalar

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
chainDir = os.path.join(root, "validation", "demToContinuum", "chute")
sys.path.insert(0, chainDir)
import chain  # noqa: E402  (units and layer_flow of the chute chain)
import report as chainReport  # noqa: E402  (metrics: surface and bulk errors as the chain computes them)

BIN = os.path.join(root, "platforms", "bin")
D, G, V = chain.D, chain.G, chain.VELOCITY_UNIT
COEFFS = os.path.join(chainDir, "fit", "granularRheologyCoeffs")


def constants():
    return chain.read_coefficients(COEFFS)


def etaS_error():
    """The fit's standard error of etaS (the '// +- ' comment of its line in the coefficients file)."""
    for line in open(COEFFS):
        m = re.match(r"^etaS\s+[-+0-9.eE]+;\s*//\s*\+-\s*([-+0-9.eE]+)", line)
        if m:
            return float(m.group(1))
    raise ValueError(f"{COEFFS}: no error of etaS")


def chain_ratios():
    """The chain's r = sigma_zz/p in simple shear at each chute's bulk state (its results.md table)."""
    ratios, section = {}, False
    for line in open(os.path.join(chainDir, "results.md")):
        if line.startswith("## Normal stresses"):
            section = True
        elif line.startswith("## "):
            section = False
        elif section and re.match(r"^\| \d+ \| \d+ \|", line):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            ratios[(int(cells[0]), int(cells[1]))] = float(cells[5])
    return ratios


def brackets(rows):
    """Per angle: (stop, flow) mass heights [d] of the highest layer that stopped and the
    lowest that flowed (None: none), and the same in nominal heights."""
    out = {}
    for r in rows:
        a = float(r["angle"])
        b = out.setdefault(a, dict(stop=None, flow=None, stopNominal=None, flowNominal=None, trials=0))
        b["trials"] += 1
        h, hn = float(r["mass_height"]), float(r["height"])
        if r["verdict"] == "stops" and (b["stop"] is None or hn > b["stopNominal"]):
            b["stop"], b["stopNominal"] = h, hn
        if r["verdict"] == "flows" and (b["flow"] is None or hn < b["flowNominal"]):
            b["flow"], b["flowNominal"] = h, hn
    return dict(sorted(out.items()))


def closed_brackets(b):
    """(theta, stop, flow) mass heights [d] of the angles of brackets(rows) where a layer stopped and one flowed."""
    return [(a, x["stop"], x["flow"]) for a, x in b.items() if x["stop"] is not None and x["flow"] is not None]


def bracket_text(x, mark=""):
    """A bracket of brackets(rows) as text: lo–hi, > lo, < hi or —; mark follows a flowing end."""
    lo, hi = (x or {}).get("stop"), (x or {}).get("flow")
    return (f"{lo:.2f}–{hi:.2f}{mark}" if lo is not None and hi is not None else
            f"> {lo:.2f}" if lo is not None else f"< {hi:.2f}{mark}" if hi is not None else "—")


def stopping(consts, amplitude, ratio, angles=(), heights=(), baseLength=0.0):
    """layerFlowProfile stopping: h_stop [d] at the angles, stopping angles [deg] at the heights [d];
    baseLength: l_b/d of the base condition g = l_b dg/dz (0: g = 0)."""
    args = ["--normal-stress-ratio", ratio, "stopping", "--amplitude", amplitude, "--base-length", baseLength]
    if angles:
        args += ["--angle", ",".join(f"{a:.10g}" for a in angles)]
    if heights:
        args += ["--layer-height", ",".join(f"{h * D:.10g}" for h in heights)]
    command = [os.path.join(BIN, "layerFlowProfile"), "--d", D, "--rhoS", chain.RHO_S, "--k", chain.K_SI,
               "--mu", chain.MU, "--set", ",".join(f"{k},{v:.10g}" for k, v in consts.items())] + args
    out = subprocess.run([str(c) for c in command], check=True, capture_output=True, text=True).stdout
    lines = [l for l in out.splitlines() if not l.startswith("#")]
    split = lines.index("height,thetaStop")
    hStop = [float(l.split(",")[1]) / D for l in lines[1:split]]
    thetaStop = [float(l.split(",")[1]) for l in lines[split + 1:]]
    return hStop, thetaStop


def pouliquen(theta, AP, t1, t2):
    t = np.tan(np.radians(theta))
    return AP * (t2 - t) / (t - t1)


def fit_pouliquen(closed):
    theta = np.array([a for a, _, _ in closed])
    y = np.log([math.sqrt(lo * hi) for _, lo, hi in closed])
    sigma = np.array([math.log(hi / lo) / math.sqrt(12) for _, lo, hi in closed])

    def residual(x):
        h = pouliquen(theta, *x)
        return (np.log(np.maximum(h, 1e-12)) - y) / sigma

    lower = [0.0, 0.0, math.tan(math.radians(max(theta))) + 1e-6]
    upper = [1e3, math.tan(math.radians(min(theta))) - 1e-6, 5.0]
    best = least_squares(residual, [3.0, math.tan(math.radians(19.5)), math.tan(math.radians(30))],
                         bounds=(lower, upper))
    dof = max(len(closed) - 3, 1)
    chi2 = float(np.sum(best.fun ** 2))
    J = best.jac
    cov = np.linalg.pinv(J.T @ J) * max(1.0, chi2 / dof)
    return dict(x=best.x, err=np.sqrt(np.diag(cov)), chi2=chi2, dof=len(closed) - 3)


def fit_amplitude(consts, ratio, closed):
    """A with mu_s = the chain's etaS, and (A, etaS) together; chi^2 in ln h."""
    theta = [a for a, _, _ in closed]
    y = np.log([math.sqrt(lo * hi) for _, lo, hi in closed])
    sigma = np.array([math.log(hi / lo) / math.sqrt(12) for _, lo, hi in closed])

    def chi2(amplitude, etaS=None):
        c = dict(consts)
        if etaS is not None:
            c["etaS"] = etaS
        h, _ = stopping(c, amplitude, ratio, angles=theta)
        if any(math.isinf(x) for x in h):
            return 1e12
        return float(np.sum(((np.log(h) - y) / sigma) ** 2))

    one = minimize_scalar(chi2, bounds=(0.01, 5.0), method="bounded", options=dict(xatol=1e-6))
    A, chiMin = one.x, one.fun
    # 1-sigma from the curvature of chi^2 (Delta chi^2 = 1), scaled by sqrt(chi^2/dof) if above 1.
    step = 1e-3 * A
    curvature = (chi2(A + step) - 2 * chiMin + chi2(A - step)) / step ** 2
    dof = len(closed) - 1
    errA = math.sqrt(2.0 / curvature) * math.sqrt(max(1.0, chiMin / max(dof, 1)))

    def residual(x):
        c = dict(consts, etaS=x[1])
        h, _ = stopping(c, x[0], ratio, angles=theta)
        return (np.log(np.maximum(h, 1e-12)) - y) / sigma

    tanMin = math.tan(math.radians(min(theta))) * ratio
    two = least_squares(residual, [A, consts["etaS"]], bounds=([0.01, 0.2], [5.0, tanMin - 1e-6]),
                        diff_step=1e-4)
    J = two.jac
    chi2two = float(np.sum(two.fun ** 2))
    cov2 = np.linalg.pinv(J.T @ J) * max(1.0, chi2two / max(len(closed) - 2, 1))
    return dict(A=A, errA=errA, chi2=chiMin, dof=dof, A2=two.x[0], etaS2=two.x[1],
                err2=np.sqrt(np.diag(cov2)), chi2two=chi2two, dof2=len(closed) - 2)


def layer(consts, ratio, height, angle, amplitude, points=4001, baseLength=0.0, model=()):
    """The 1-D layer (layerFlowProfile non-local-chute; amplitude 0 = the local law): z [m], u [m/s];
    baseLength > 0: the robin base g = l_b dg/dz, l_b = baseLength d; model: more options of
    non-local-chute (e.g. the flow-dependent amplitude's)."""
    rho = consts.pop("_rho")
    base = ["--base-fluidity", "robin", "--base-length", baseLength] if baseLength > 0 and amplitude > 0 else []
    rows, comments, cpu = chain.layer_flow(BIN, consts, "--rho", rho, "--gravity", G, "--height", height * D,
                                           "--points", points, "--normal-stress-ratio", ratio, "non-local-chute",
                                           "--angle", angle, "--amplitude", amplitude, *base, *model)
    consts["_rho"] = rho
    z = [r["z"] for r in rows]
    u = [r["u"] for r in rows]
    mean = sum(0.5 * (u[i] + u[i + 1]) * (z[i + 1] - z[i]) for i in range(len(z) - 1)) / z[-1]
    gRatio = [r["g"] / r["gLoc"] if r["gLoc"] > 0 else float("nan") for r in rows]
    return dict(z=z, u=u, I=[r["I"] for r in rows], surface=u[-1], mean=mean, cpu=cpu, gRatio=gRatio)


def chain_states(consts, ratios, amplitude):
    states = []
    for path in sorted(glob.glob(os.path.join(chainDir, "dem", "h*a*t*.json"))):
        c = chain.read_chute(path[:-5])
        summary = c["summary"]
        r = summary["results"]
        h, a = int(summary["input"]["height"]), int(summary["input"]["angle"])
        c.update(h=h, angle=a, height=r["height"], ratio=ratios[(h, a)],
                 meanVelocity=r["flux"]["mean"] / (r["bulk_phi"] * r["height"]), steady=r["steady"])
        withRho = dict(consts, _rho=chain.RHO_S * r["bulk_phi"])
        for name, A in (("local", 0.0), ("nonLocal", amplitude)):
            c[name] = layer(withRho, c["ratio"], r["height"], a, A)
            c[name + "Metrics"] = chainReport.metrics(c, c[name], dict(VELOCITY_UNIT=V, D=D))
        states.append(c)
    return states


def fluidity_ratios(states, consts):
    """g_DEM / g_loc in each DEM bin with phi > 0.3: the DEM's gammaDot / mu against the local fluidity
    of the law at the bin's own stress ratio mu = r tau/sigma_zz and sigma_zz (layerFlowProfile law
    --stress-ratio); and the 1-D non-local layer's g / g_loc at the same heights above its base."""
    for c in states:
        bins = [row for row in c["profiles"] if row["phi"] > 0.3 and row["sigma_zz"] > 0 and row["tau"] > 0]
        mu = [c["ratio"] * row["tau"] / row["sigma_zz"] for row in bins]
        rows, _, _ = chain.layer_flow(BIN, consts, "--normal-stress-ratio", c["ratio"], "law",
                                      "--p", ",".join(f"{row['sigma_zz'] * chain.STRESS_UNIT:.10g}" for row in bins),
                                      "--gamma-dot", ",".join("0" for _ in bins),
                                      "--stress-ratio", ",".join(f"{m:.10g}" for m in mu))
        c["fluidity"] = []
        for row, m, law in zip(bins, mu, rows):
            gDEM = max(row["shear_rate"], 0.0) * chain.RATE_UNIT / m
            ratio = gDEM / law["gLoc"] if law["gLoc"] > 0 else float("nan")
            c["fluidity"].append((row["z"] - c["z0"], ratio))


def fit_amplitude_to_velocities(consts, ratios):
    """The A that the chain's steady surface velocities would want (least squares of the relative
    surface-velocity errors of the 1-D non-local layers): not the calibration, a check of it."""
    def cost(A):
        return statistics.mean(c["nonLocalMetrics"]["surfaceError"] ** 2 for c in chain_states(consts, ratios, A))
    best = minimize_scalar(cost, bounds=(0.0, 2.0), method="bounded", options=dict(xatol=2e-3))
    return best.x, math.sqrt(best.fun)


VELOCITY_SIGMA = 0.05  # weight of a relative surface-velocity error in the joint fit: the goal's 5 %
FIT_POINTS = 1001      # nodes of the 1-D layers inside the fits (4001 in the tables: u_s within 1e-4)
GOAL_H, GOAL_U = 0.10, 0.05


def state_inputs(ratios):
    """The chain's steady DEM chutes as the 1-D layers need them (no profiles)."""
    out = []
    for path in sorted(glob.glob(os.path.join(chainDir, "dem", "h*a*t*.json"))):
        summary = json.load(open(path))
        r = summary["results"]
        h, a = int(summary["input"]["height"]), int(summary["input"]["angle"])
        out.append(dict(h=h, angle=a, height=r["height"], rho=chain.RHO_S * r["bulk_phi"], ratio=ratios[(h, a)],
                        us=r["surface_velocity"]))
    return out


def surface_errors(consts, inputs, amplitude, baseLength, points=FIT_POINTS):
    """Relative surface-velocity errors of the 1-D layers against the DEM's steady chutes."""
    return [layer(dict(consts, _rho=x["rho"]), x["ratio"], x["height"], x["angle"], amplitude, points=points,
                  baseLength=baseLength)["surface"] / V / x["us"] - 1 for x in inputs]


def bracket_misfit(h, lo, hi):
    """A model h_stop against a DEM bracket: 0 inside it, else the relative distance to its nearer end."""
    return (h - hi) / hi if h > hi else ((h - lo) / lo if h < lo else 0.0)


def bracket_data(closed):
    theta = [a for a, _, _ in closed]
    y = np.log([math.sqrt(lo * hi) for _, lo, hi in closed])
    sigma = np.array([math.log(hi / lo) / math.sqrt(12) for _, lo, hi in closed])
    return theta, y, sigma


def fit_amplitude_brackets(consts, ratio, closed, baseLength):
    """A fitted to the brackets alone at a fixed base length (chi^2 in ln h)."""
    theta, y, sigma = bracket_data(closed)

    def chi2(amplitude):
        h, _ = stopping(consts, amplitude, ratio, angles=theta, baseLength=baseLength)
        if any(not (0 < x < math.inf) for x in h):
            return 1e12
        return float(np.sum(((np.log(h) - y) / sigma) ** 2))

    best = minimize_scalar(chi2, bounds=(0.01, 8.0), method="bounded", options=dict(xatol=1e-5))
    return best.x, best.fun


def fit_amplitude_velocities(consts, inputs, baseLength):
    """A fitted to the steady surface velocities alone at a fixed base length."""
    def cost(A):
        return statistics.mean(e * e for e in surface_errors(consts, inputs, A, baseLength))
    best = minimize_scalar(cost, bounds=(0.01, 3.0), method="bounded", options=dict(xatol=2e-3))
    return best.x, math.sqrt(best.fun)


def fit_joint(consts, ratio, closed, inputs, muSFree):
    """(A, l_b) or (A, l_b, mu_s = etaS) by least squares on the brackets (ln h, sigma of the bracket) and the
    steady surface velocities (relative error, sigma VELOCITY_SIGMA) together; l_b fitted in ln."""
    theta, y, sigma = bracket_data(closed)

    def unpack(x):
        c = dict(consts, etaS=x[2]) if muSFree else dict(consts)
        return c, x[0], math.exp(x[1])

    def residual(x):
        c, A, lb = unpack(x)
        h, _ = stopping(c, A, ratio, angles=theta, baseLength=lb)
        rh = (np.log(np.maximum(h, 1e-12)) - y) / sigma
        ru = np.array(surface_errors(c, inputs, A, lb)) / VELOCITY_SIGMA
        return np.concatenate([np.where(np.isfinite(rh), rh, 1e3), ru])

    # Start from the best point of a coarse grid (the cost has a long curved valley).
    grid = [(A, lb) for A in (0.5, 1.0, 1.5, 2.0, 3.0) for lb in (0.3, 1.0, 3.0, 10.0)]
    start = min(grid, key=lambda p: float(np.sum(residual([p[0], math.log(p[1])] +
                                                          ([consts["etaS"]] if muSFree else [])) ** 2)))
    x0 = [start[0], math.log(start[1])] + ([consts["etaS"]] if muSFree else [])
    lower = [0.01, math.log(1e-2)] + ([0.2] if muSFree else [])
    tanMin = math.tan(math.radians(min(theta))) * ratio
    upper = [8.0, math.log(1e2)] + ([tanMin - 1e-6] if muSFree else [])
    best = least_squares(residual, x0, bounds=(lower, upper), diff_step=1e-3)
    n = len(best.fun)
    chi2 = float(np.sum(best.fun ** 2))
    dof = n - len(best.x)
    cov = np.linalg.pinv(best.jac.T @ best.jac) * max(1.0, chi2 / dof)
    err = np.sqrt(np.diag(cov))
    c, A, lb = unpack(best.x)
    atBound = [name for name, x, lo, hi in zip(("A", "l_b", "mu_s"), best.x, lower, upper)
               if abs(x - lo) < 1e-6 * max(1.0, abs(lo)) or abs(x - hi) < 1e-6 * max(1.0, abs(hi))]
    return dict(consts=c, A=A, errA=err[0], lb=lb, errLb=lb * err[1], etaS=c["etaS"], atBound=atBound,
                errEtaS=err[2] if muSFree else 0.0, chi2=chi2, dof=dof,
                chi2h=float(np.sum(best.fun[:len(closed)] ** 2)), chi2u=float(np.sum(best.fun[len(closed):] ** 2)),
                muSFree=muSFree)


def tradeoff(consts, ratio, closed, inputs, lengths=(0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0)):
    """At each fixed l_b: A from the brackets alone and the velocities it gives; A from the velocities alone
    and the h_stop it gives."""
    theta = [a for a, _, _ in closed]
    rows = []
    for lb in lengths:
        Ah, chi2h = fit_amplitude_brackets(consts, ratio, closed, lb)
        eu = surface_errors(consts, inputs, Ah, lb)
        Au, rmsU = fit_amplitude_velocities(consts, inputs, lb)
        withinU = sum(abs(e) <= GOAL_U for e in surface_errors(consts, inputs, Au, lb))
        hu, _ = stopping(consts, Au, ratio, angles=theta, baseLength=lb)
        ratioH = math.exp(statistics.mean(math.log(h / math.sqrt(lo * hi)) for h, (_, lo, hi) in zip(hu, closed)))
        rows.append(dict(lb=lb, Ah=Ah, chi2h=chi2h, rmsAtAh=math.sqrt(statistics.mean(e * e for e in eu)),
                         worstAtAh=max(eu, key=abs), Au=Au, rmsU=rmsU, withinU=withinU,
                         hRatioAtAu=ratioH))
        print(f"analysis: trade-off l_b = {lb:g}: A_h = {Ah:.3f}, A_u = {Au:.3f}", file=sys.stderr)
    return rows


def near_threshold(rows, b, ratio):
    """The DEM's lowest flowing layer at each angle with a closed bracket: angle, mass height [d], its
    surface velocity [sqrt(g d)], bulk density [kg/m3], and the bracket."""
    out = []
    for a, x in b.items():
        if x["stop"] is None or x["flow"] is None:
            continue
        r = next(r for r in rows if float(r["angle"]) == a and float(r["height"]) == x["flowNominal"])
        out.append(dict(angle=a, height=float(r["mass_height"]), us=float(r["surface_velocity"]),
                        rho=chain.RHO_S * float(r["bulk_phi"]), lo=x["stop"], hi=x["flow"], ratio=ratio))
    return out


def saddle_node_stopping(consts, ratio, angles, model, points, tolerance, rho, search):
    """h_stop (the saddle-node of the flowing branch) and h_start [d] at the angles, from layerFlowProfile
    stopping with a bistable model's options (model: --amplitude ... and --weakening or --resting-amplitude
    ...; search: the (lowest, highest) h_stop searched [d])."""
    command = [os.path.join(BIN, "layerFlowProfile"), "--d", D, "--rhoS", chain.RHO_S, "--k", chain.K_SI,
               "--mu", chain.MU, "--set", ",".join(f"{k},{v:.10g}" for k, v in consts.items()),
               "--normal-stress-ratio", ratio, "--points", points, "--rho", rho, "stopping", *model,
               "--angle", ",".join(f"{a:.10g}" for a in angles), "--search-lower", search[0],
               "--search-upper", search[1], "--search-tolerance", tolerance]
    out = subprocess.run([str(c) for c in command], check=True, capture_output=True, text=True).stdout
    lines = [l for l in out.splitlines() if not l.startswith("#")]
    i = lines.index("theta,hStop,hStart")
    rows = [l.split(",") for l in lines[i + 1:lines.index("height,thetaStop")]]
    return [float(r[1]) / D for r in rows], [float(r[2]) / D for r in rows]


def plot_dem_layers(ax, rows, states, angle):
    """One angle's DEM against h: the trials (flows, stops) and the chain's steady chutes; axes and title.
    Returns the DEM's surface velocities drawn (for the caller's y range)."""
    fl = [r for r in rows if float(r["angle"]) == angle]
    ax.plot([float(r["mass_height"]) for r in fl if r["verdict"] == "flows"],
            [float(r["surface_velocity"]) for r in fl if r["verdict"] == "flows"], "g^", label="DEM trial: flows")
    ax.plot([float(r["mass_height"]) for r in fl if r["verdict"] == "stops"],
            [0.0 for r in fl if r["verdict"] == "stops"], "rv", label="DEM trial: stops")
    st = [c for c in states if c["angle"] == angle]
    ax.plot([c["height"] for c in st], [c["summary"]["results"]["surface_velocity"] for c in st], "ko",
            label="DEM steady chute (chain)")
    ax.set_xscale("log")
    ax.set_xlabel("h [d] (mass height)")
    ax.set_ylabel("u_s [sqrt(g d)]")
    ax.set_title(f"theta = {angle:g}°")
    return [float(r["surface_velocity"]) for r in fl if r["verdict"] == "flows"] + [
        c["summary"]["results"]["surface_velocity"] for c in st]


def pct(x):
    return f"{100 * x:+.1f} %"


def main():
    global here
    import argparse
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--dem", default=os.path.join(here, "dem"), help="folder of hstop.csv and protocol.json")
    parser.add_argument("--output", default=here, help="where results.md and the PNGs go")
    args = parser.parse_args()
    demDir, here = args.dem, args.output
    started = time.time()
    rows = list(csv.DictReader(open(os.path.join(demDir, "hstop.csv"))))
    consts = constants()
    ratios = chain_ratios()
    rMean = statistics.mean(ratios.values())
    b = brackets(rows)
    closed = closed_brackets(b)
    print(f"analysis: {len(rows)} trials, {len(closed)} closed brackets", file=sys.stderr)
    P = fit_pouliquen(closed) if len(closed) >= 4 else None
    F = fit_amplitude(consts, rMean, closed)
    A = F["A"]
    states = chain_states(consts, ratios, A)
    fluidity_ratios(states, consts)
    F["Avelocity"], F["rmsVelocity"] = fit_amplitude_to_velocities(consts, ratios)
    for c, v in zip(states, chain_states(consts, ratios, F["Avelocity"])):
        c["velocityFit"], c["velocityFitMetrics"] = v["nonLocal"], v["nonLocalMetrics"]
    hAtVelocityFit, _ = stopping(consts, F["Avelocity"], rMean, angles=[a for a, _, _ in closed])
    F["hStopRatioAtVelocityFit"] = math.exp(statistics.mean(
        math.log(h / math.sqrt(lo * hi)) for h, (_, lo, hi) in zip(hAtVelocityFit, closed)))

    # Model h_stop and the flow rule.
    thetas = [a for a in b]
    hModel, _ = stopping(consts, A, rMean, angles=thetas)
    for c in states:
        c["hStopModel"] = stopping(consts, A, c["ratio"], angles=[c["angle"]])[0][0]
        c["hStopDEM"] = float(pouliquen(c["angle"], *P["x"])) if P else float("nan")

    # The robin base: joint fits, the trade-off at fixed l_b, the lowest flowing layers.
    inputs = state_inputs(ratios)
    theta = [a for a, _, _ in closed]
    R = dict(joint=[])
    for muSFree in (False, True):
        J = fit_joint(consts, rMean, closed, inputs, muSFree)
        print(f"analysis: joint fit{' with mu_s' if muSFree else ''}: A = {J['A']:.3f}, l_b = {J['lb']:.3f}, "
              f"mu_s = {J['etaS']:.4f}, chi2 = {J['chi2']:.1f}", file=sys.stderr)
        J["hStop"], _ = stopping(J["consts"], J["A"], rMean, angles=theta, baseLength=J["lb"])
        J["hStopAll"], _ = stopping(J["consts"], J["A"], rMean, angles=list(b), baseLength=J["lb"])
        J["misfit"] = [bracket_misfit(h, lo, hi) for h, (_, lo, hi) in zip(J["hStop"], closed)]
        J["states"] = []
        for c in states:
            entry = layer(dict(J["consts"], _rho=chain.RHO_S * c["summary"]["results"]["bulk_phi"]), c["ratio"],
                          c["height"], c["angle"], J["A"], baseLength=J["lb"])
            m = chainReport.metrics(c, entry, dict(VELOCITY_UNIT=V, D=D))
            hs = stopping(J["consts"], J["A"], c["ratio"], angles=[c["angle"]], baseLength=J["lb"])[0][0]
            J["states"].append(dict(entry=entry, metrics=m, hOverHStop=c["height"] / hs))
        R["joint"].append(J)
    R["tradeoff"] = tradeoff(consts, rMean, closed, inputs)
    R["near"] = near_threshold(rows, b, rMean)
    R["A0"] = A
    for x in R["near"]:
        x["model"] = []
        for cm, Am, lb in [(consts, A, 0.0)] + [(J["consts"], J["A"], J["lb"]) for J in R["joint"]]:
            e = layer(dict(cm, _rho=x["rho"]), rMean, x["height"], x["angle"], Am, baseLength=lb)
            hs = stopping(cm, Am, rMean, angles=[x["angle"]], baseLength=lb)[0][0]
            x["model"].append(dict(us=e["surface"] / V, hOverHStop=x["height"] / hs, hStop=hs))
        # The model's own branch just above its threshold: 2 % and 15 % above h_stop ((A, l_b) fit).
        J = R["joint"][0]
        x["branch"] = [layer(dict(J["consts"], _rho=x["rho"]), rMean, f * x["model"][1]["hStop"], x["angle"], J["A"],
                             baseLength=J["lb"])["surface"] / V for f in (1.02, 1.15)]
        # The laws that fit the flowing states, at the same layer: the local law and the velocities' A.
        x["local"] = layer(dict(consts, _rho=x["rho"]), rMean, x["height"], x["angle"], 0.0)["surface"] / V
        x["velocityFit"] = layer(dict(consts, _rho=x["rho"]), rMean, x["height"], x["angle"],
                                 F["Avelocity"])["surface"] / V
    R["Avelocity"] = F["Avelocity"]

    # A rate-weakening fluidity law near rest (weakening.py): joint fits, the abrupt stop, weakening.png.
    import weakening
    W = weakening.run(consts, rMean, closed, b, rows, states, inputs, F, chainDir, demDir)
    R["weakening"] = W
    # A flow-dependent amplitude (amplitude.py): joint fits, h_start, the abrupt stop, amplitude.png.
    # The layer-at-rest protocols (hstop.py --from-rest, --raise): h_start brackets, one set per protocol
    # (a protocol's tables may be split by angle: hraise-24.csv, ...).
    starts = {}
    for table in sorted(glob.glob(os.path.join(demDir, "hstart*.csv")) + glob.glob(os.path.join(demDir, "hraise*.csv"))):
        stem = os.path.splitext(os.path.basename(table))[0]
        p = json.load(open(os.path.join(demDir, f"protocol-{stem}.json")))
        kind = f"from {p['from_rest']:g}°" if "from_rest" in p else f"raised by {p['raise_by']:g}°"
        entry = starts.setdefault(kind, dict(rows=[], protocol=p))
        entry["rows"] += list(csv.DictReader(open(table)))
    # the gentle protocol's closed h_start brackets go into a third joint fit
    raised = next((v for k, v in starts.items() if k.startswith("raised")), None)
    startClosed = []
    if raised:
        startClosed = [(a, x["stop"], x["flow"]) for a, x in brackets(raised["rows"]).items()
                       if x["stop"] is not None and x["flow"] is not None]
    import amplitude
    R["amplitude"] = amplitude.run(consts, rMean, closed, b, rows, inputs, startClosed)
    # A Froude-number stop on the short-length law (froude.py).
    import froude
    R["froude"] = froude.run(consts, rMean, closed, b, F["Avelocity"])
    R["froude"].update(rmsVelocityFit=F["rmsVelocity"], rmsLocal=math.sqrt(statistics.mean(
        c["localMetrics"]["surfaceError"] ** 2 for c in states)), A=A, chi2A=F["chi2"])
    R["boxes"] = {}
    for table in sorted(glob.glob(os.path.join(demDir, "hstop-box*.csv"))):
        stem = os.path.splitext(os.path.basename(table))[0]
        box = json.load(open(os.path.join(demDir, f"protocol-{stem}.json")))["box"]
        boxRows = list(csv.DictReader(open(table)))
        R["boxes"][box] = (brackets(boxRows), boxRows)
    if starts:
        R["amplitude"].update(starts={k: dict(brackets=brackets(v["rows"]), protocol=v["protocol"])
                                      for k, v in starts.items()}, lowered=b)

    write_calibration(os.path.join(here, "calibration.json"), rMean, A, F["Avelocity"], P, R["amplitude"])

    p = json.load(open(os.path.join(demDir, "protocol.json")))
    protocol = dict(lowering=p["lowering"], prep=p["prep_time"], trial=p["trial_time"], rest=p["rest_energy"],
                    restTime=p["rest_time"], maxTime=p["max_time"], flowEnergy=p["flow_energy"],
                    flowRatio=p["flow_ratio"])
    write_report(b, closed, P, F, rMean, states, hModel, rows, consts, protocol, R)
    plots(b, P, F, rMean, states, consts, R)
    weakening.plot(W, rows, states, here, F)
    amplitude.plot(R["amplitude"], rows, states, here, rMean)
    froude.plot(R["froude"], b, closed, here)
    print(f"analysis: done in {time.time() - started:.0f} s; {here}/results.md", file=sys.stderr)


def write_calibration(path, rMean, A, Avelocity, P, M):
    """The fitted constants, for the studies that use them (thinLayers/, deposit/): atomic write."""
    data = dict(normalStressRatio=rMean, amplitudeBrackets=A, amplitudeVelocities=Avelocity,
                pouliquen=dict(A_P=P["x"][0], tanTheta1=P["x"][1], tanTheta2=P["x"][2]) if P else None,
                flowDependent=[dict(amplitude=F["A"], restingAmplitude=F["resting"], amplitudeInertialNumber=F["IA"],
                                    amplitudeStress=F["stress"], etaS=F["muS"], etaSFree=F["muSFree"],
                                    withStart=bool(F.get("starts")))
                               for F in M["fits"] + M.get("stressFits", [])])
    with open(path + ".tmp", "w") as f:
        json.dump(data, f, indent=1)
    os.replace(path + ".tmp", path)


def machine():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return "unknown CPU"


HEADER = """# The non-local law calibrated by the DEM: h_stop(theta)

Written by `validation/nonLocal/run` (`--analysis`: from the committed `dem/`) on {date} UTC; {machine},
{cpus} vCPUs shared with other jobs (every DEM run one thread, nice 15). Model numbers from
`layerFlowProfile` (`stopping`, `non-local-chute`, `law --stress-ratio`), i.e. the core's
`nonLocalFluidity`.

## Protocol

- **DEM** (`hstop.py`): `granularChute` at the chain's contact law (Hooke, mu = 0.5, e = 0.88313,
  k_t = 2/7 k_n, K = 2e5, packing base of seed 1, 10 x 10 d box). A flowing layer whose angle is
  lowered (Silbert et al., PRE 64, 051302, 2001): a layer of nominal height h (0.6 L W h/(pi/6)
  spheres) is poured at theta + {lowering:g} deg and flows there for {prep:g} sqrt(d/g); its final state
  (positions, velocities) is continued at theta. **Stops**: the kinetic energy per
  mobile sphere stays below {rest:g} m g d (r.m.s. speed {speed:.1e} sqrt(g d)) for {restTime:g} sqrt(d/g)
  (`--stop-at-rest`) within {maxTime:g} sqrt(d/g); a layer already at rest at theta + {lowering:g} deg
  stops at theta too. **Flows**: after {trial:g} sqrt(d/g) the mean kinetic energy of the last 50 is at
  least {flowEnergy:g} m g d and at least {flowRatio:g} of the 50 before (clearly sustained), or it has not
  come to rest by {maxTime:g} (a trial that is neither after {trial:g} is run again to {maxTime:g}: the
  engine is deterministic, so that is one long run; column `extended`). Bisection in h on a log grid from 4 to 40 d (ratio
  1.155) at each angle; the bracket's heights are the layers' mass heights (mobile volume / (area x
  bulk phi)), the continuum's layer height as in the chain. One realisation per trial: near h_stop
  the outcome is random (intermittent flows), so a bracket is one sample of a fuzzy threshold.
- **1-D model**: the fluidity equation across the layer, g = 0 at the base (or the robin base g = l_b
  dg/dz, last section), dg/dz = 0 at the surface, mu = r tan theta at every depth with the chain's
  fitted constants (eta against sigma_zz, r = sigma_zz/p of simple shear: {r:.3f} mean of the chain's
  states). Its h_stop is the closed form (pi/2) A d / sqrt(r tan theta - mu_s), mu_s = etaS (robin:
  xi atan(xi / l_b), xi = A d / sqrt(r tan theta - mu_s)).
- **Fits**: ln h at each closed bracket's geometric midpoint, sigma = ln(hi/lo)/sqrt(12) (a uniform
  law over the bracket); errors 1 sigma from the curvature, scaled by sqrt(chi^2/dof) where that
  exceeds 1. A is fitted here, not in granularFit: the data are stop/flow brackets of chutes, not
  simple-shear states, and the model's h_stop comes from the same tool that draws the curves.
"""


def write_boxes(w, boxes, rows, b):
    """The stop/flow trials in a larger box (hstop.py --box) beside the 10 d box's at the same height."""
    if boxes:
        w("**The box.** The same protocol in a larger periodic box (`hstop.py --box`, `dem/hstop-box*.csv`, "
          "`dem/runs-box*/`): does the 10 x 10 d box set the stopping heights? Each trial beside the 10 d box's "
          "at the same nominal height (kinetic energy per sphere over the last 50 sqrt(d/g) of the trial, m g d, "
          "and its ratio to the 50 before).\n")
        w("| box [d] | theta | h (mass height) [d] | verdict, ended at, energy, ratio | the 10 d box: verdict, ended "
          "at, energy, ratio | the 10 d box's bracket [d] |")
        w("|---|---|---|---|---|---|")

        def trial_cells(r):
            return f"{r['verdict']}, {float(r['ended_at']):.0f}, {float(r['energy_end']):.2g}, {r['energy_ratio']}"

        for box, (bb, boxRows) in sorted(boxes.items()):
            for r in boxRows:
                a = float(r["angle"])
                ref = next((x for x in rows if float(x["angle"]) == a and x["height"] == r["height"]), None)
                bracket = b.get(a, {})
                w(f"| {box:g} | {a:g} | {r['height']} ({float(r['mass_height']):.2f}) | {trial_cells(r)} | "
                  + (trial_cells(ref) if ref else "—") + " | "
                  + (f"{bracket['stop']:.2f}–{bracket['flow']:.2f}" if bracket.get("stop") and bracket.get("flow")
                     else "—") + " |")
        w("")
        w("The brackets of both boxes (mass heights; the larger box's trials started at the 10 d box's bracket and "
          "walked outwards, `hstop.py --prior`). † : the flowing end flowed only in the sense that it had not come "
          "to rest by the trial's end (not clearly flowing after 200 sqrt(d/g), run on to 600): near h_stop the "
          "flow is intermittent, and a longer trial might see it stop.\n")
        w("| theta | 10 d box [d] | " + " | ".join(f"{box:g} d box [d] | midpoints' ratio" for box in sorted(boxes))
          + " |")
        w("|---|---|" + "---|---|" * len(boxes))

        def text(x, trials):
            r = next((r for r in trials if r["verdict"] == "flows" and float(r["height"]) == x.get("flowNominal")
                      and float(r["angle"]) == x.get("angle")), None)
            return bracket_text(x, " †" if r is not None and r["extended"] else "")

        for a in sorted({a for _, (bb, _) in boxes.items() for a in bb}):
            cells = []
            for box, (bb, boxRows) in sorted(boxes.items()):
                x = bb.get(a, {})
                both = all(y.get("stop") and y.get("flow") for y in (x, b.get(a, {})))
                ratio = math.sqrt(x["stop"] * x["flow"] / (b[a]["stop"] * b[a]["flow"])) if both else None
                cells.append(f"{text(dict(x, angle=a), boxRows)} | " + (f"{ratio:.2f}" if ratio else "—"))
            w(f"| {a:g} | {text(dict(b.get(a, {}), angle=a), rows)} | " + " | ".join(cells) + " |")
        w("")


def write_report(b, closed, P, F, rMean, states, hModel, rows, consts, args, R):
    lines = []
    w = lines.append
    cpu = sum(float(r["cpu_prep_s"]) + float(r["cpu_trial_s"]) for r in rows)
    w(HEADER.format(date=time.strftime("%Y-%m-%d %H:%M", time.gmtime()), machine=machine(), cpus=os.cpu_count(),
                    lowering=args["lowering"], prep=args["prep"], trial=args["trial"], rest=args["rest"],
                    maxTime=args["maxTime"], flowEnergy=args["flowEnergy"], flowRatio=args["flowRatio"],
                    speed=math.sqrt(2 * args["rest"]), restTime=args["restTime"], r=rMean))
    w("## DEM stop/flow brackets\n")
    w("| theta | trials | stops at h (mass height) | flows at h (mass height) | h_stop bracket [d] | "
      "1-D model h_stop [d] (A fitted) |")
    w("|---|---|---|---|---|---|")
    for (a, x), hm in zip(b.items(), hModel):
        stop = f"{x['stopNominal']:g} ({x['stop']:.2f})" if x["stop"] is not None else "—"
        flow = f"{x['flowNominal']:g} ({x['flow']:.2f})" if x["flow"] is not None else "—"
        if x["stop"] is not None and x["flow"] is not None:
            rng = f"{x['stop']:.2f}–{x['flow']:.2f}"
        elif x["flow"] is not None:
            rng = f"< {x['flow']:.2f}"
        else:
            rng = f"> {x['stop']:.2f}"
        w(f"| {a:g} | {x['trials']} | {stop} | {flow} | {rng} | {hm:.2f} |")
    stops = [r for r in rows if r["stopped_in"] == "trial"]
    late = [r for r in stops if float(r["at_rest_from"]) + args["restTime"] > args["trial"]]
    times = sorted(float(r["at_rest_from"]) for r in stops)
    w(f"\nStopping takes long near h_stop: the {len(stops)} layers that stopped in the trial came to rest "
      f"{times[0]:.0f}–{times[-1]:.0f} sqrt(d/g) after the lowering (median {statistics.median(times):.0f}); "
      f"{len(late)} of them were confirmed at rest only after {args['trial']:g} ("
      + ", ".join(f"{float(r['angle']):g}° h = {float(r['height']):g}" for r in late)
      + f"): a criterion of {args['trial']:g} sqrt(d/g) would have counted them as flowing and put those "
      "brackets lower. "
      f"{sum(1 for r in rows if r['extended'] and r['verdict'] == 'flows')} trials still flowed at "
      f"{args['maxTime']:g}.\n")
    w(f"\n{len(rows)} trials, {cpu:.0f} s CPU in all (`dem/hstop.csv`, one line per trial; summaries and "
      "energy traces in `dem/runs/`).\n")
    write_boxes(w, R.get("boxes", {}), rows, b)
    if P:
        AP, t1, t2 = P["x"]
        e = P["err"]
        w(f"Pouliquen's form fitted to the {len(closed)} closed brackets: A_P = {AP:.2f} ± {e[0]:.2f}, "
          f"theta1 = {math.degrees(math.atan(t1)):.2f}° (tan {t1:.4f} ± {e[1]:.4f}), theta2 = "
          f"{math.degrees(math.atan(t2)):.2f}° (tan {t2:.4f} ± {e[2]:.4f}); chi^2 = {P['chi2']:.2f} for "
          f"{P['dof']} degrees of freedom.\n")
    w(f"Non-local amplitude (mu_s = etaS = {consts['etaS']:.4f} of the chain's fit, r = {rMean:.3f}): "
      f"**A = {F['A']:.3f} ± {F['errA']:.3f}** (chi^2 = {F['chi2']:.2f} for {F['dof']} degrees of freedom). "
      f"With mu_s free: A = {F['A2']:.3f} ± {F['err2'][0]:.3f}, mu_s = {F['etaS2']:.4f} ± {F['err2'][1]:.4f} "
      f"(chi^2 = {F['chi2two']:.2f} for {F['dof2']}).\n")
    w("## The chain's steady DEM chutes: local and non-local 1-D layers\n")
    w(f"Our fit, eta against sigma_zz (the chain's r per state), layer height = the DEM's mass height, "
      f"A = {F['A']:.3f}. Surface velocity (sqrt(g d)), its error against the DEM, bulk L2 of u.\n")
    w(f"| h | theta | DEM u_s | local u_s | local error | local L2 | non-local u_s | non-local error | "
      f"non-local L2 | h/h_stop (model) | error at A = {F['Avelocity']:.3f} (velocity fit) |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    for c in states:
        m0, m1 = c["localMetrics"], c["nonLocalMetrics"]
        w(f"| {c['h']} | {c['angle']} | {c['summary']['results']['surface_velocity']:.3g} | {m0['surface']:.3g} | "
          f"{pct(m0['surfaceError'])} | {100 * m0['L2']:.1f} % | {m1['surface']:.3g} | {pct(m1['surfaceError'])} | "
          f"{100 * m1['L2']:.1f} % | {c['height'] / c['hStopModel']:.2f} | "
          f"{pct(c['velocityFitMetrics']['surfaceError'])} |")
    rms = lambda key: math.sqrt(statistics.mean(c[key]["surfaceError"] ** 2 for c in states))  # noqa: E731
    w(f"\nr.m.s. surface-velocity error over the {len(states)} states: local {100 * rms('localMetrics'):.1f} %, "
      f"non-local at the h_stop calibration {100 * rms('nonLocalMetrics'):.1f} %. The A these velocities "
      f"alone would want (least squares of the relative errors, a check, not the calibration): "
      f"A = {F['Avelocity']:.3f} (r.m.s. error {100 * F['rmsVelocity']:.1f} %), at which the model's h_stop is "
      f"{F['hStopRatioAtVelocityFit']:.2f} times the DEM's (geometric mean over the closed brackets): no single "
      f"A gives both the DEM's stopping heights and its flowing thin layers.\n")
    w("\n## Fluidity near the base and the surface: DEM against the 1-D layers\n")
    w("g/g_loc: the DEM's gammaDot/mu in a bin over the local fluidity of the law at the bin's own mu and "
      "sigma_zz, at the height above the continuum's base (the DEM surface minus the mass height); the 1-D "
      "non-local layer's g/g_loc at the same height. 1 everywhere is the local law.\n")
    J = R["joint"][0]
    w(f"| h | theta | z of the bins [d] | DEM g/g_loc | 1-D non-local g/g_loc | 1-D robin base (A = {J['A']:.2f}, "
      f"l_b = {J['lb']:.2f} d, joint fit) |")
    w("|---|---|---|---|---|---|")
    for c, s in zip(states, J["states"]):
        zs = [z for z, _ in c["fluidity"]]
        dem = " ".join(f"{x:.2f}" for _, x in c["fluidity"])
        at = lambda e: " ".join(f"{chainReport.interpolate([z / D for z in e['z']], e['gRatio'], z):.2f}"  # noqa: E731
                                for z in zs)
        w(f"| {c['h']} | {c['angle']} | {' '.join(f'{z:.1f}' for z in zs)} | {dem} | {at(c['nonLocal'])} | "
          f"{at(s['entry'])} |")
    w("\n## Pouliquen's flow rule\n")
    w("| h | theta | DEM u_mean/sqrt(g h) | h/h_stop (DEM, Pouliquen fit) | non-local u_mean/sqrt(g h) | "
      "h/h_stop (model) |")
    w("|---|---|---|---|---|---|")
    for c in states:
        frDEM = c["meanVelocity"] / math.sqrt(c["height"])
        frModel = c["nonLocal"]["mean"] / V / math.sqrt(c["height"])
        w(f"| {c['h']} | {c['angle']} | {frDEM:.3f} | {c['height'] / c['hStopDEM']:.2f} | {frModel:.3f} | "
          f"{c['height'] / c['hStopModel']:.2f} |")
    fitBeta = lambda fr, x: sum(f * y for f, y in zip(fr, x)) / sum(y * y for y in x)  # noqa: E731
    frD = [c["meanVelocity"] / math.sqrt(c["height"]) for c in states]
    xD = [c["height"] / c["hStopDEM"] for c in states]
    frM = [c["nonLocal"]["mean"] / V / math.sqrt(c["height"]) for c in states]
    xM = [c["height"] / c["hStopModel"] for c in states]
    betaD, betaM = fitBeta(frD, xD), fitBeta(frM, xM)
    w(f"\nbeta (least squares through the origin): DEM {betaD:.3f}, 1-D non-local {betaM:.3f} "
      f"(Pouliquen 1999, glass beads: 0.136).\n")
    write_robin(w, R, closed, states, rMean)
    import weakening
    weakening.write(w, R["weakening"], closed, b, state_inputs(chain_ratios()), F, rMean, consts["etaS"])
    import amplitude
    joint = R["joint"][0]["states"]  # the robin base's (A, l_b) fit at etaS
    others = dict(constant=rms("nonLocalMetrics"), robin=amplitude.rms([x["metrics"]["surfaceError"] for x in joint]),
                  weakening=amplitude.rms(R["weakening"]["joint"]["uErr"]))
    amplitude.write(w, R["amplitude"], closed, state_inputs(chain_ratios()), rMean, consts["etaS"], etaS_error(),
                    others)
    import froude
    froude.write(w, R["froude"], closed, b)
    w("![h_stop and the flow rule](hstop.png)\n\n![profiles](profiles.png)\n\n![fluidity](fluidity.png)\n")
    with open(os.path.join(here, "results.md.tmp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(os.path.join(here, "results.md.tmp"), os.path.join(here, "results.md"))


def write_robin(w, R, closed, states, rMean):
    w("\n## A robin base g = l_b dg/dz: one set of constants for h_stop and the steady velocities?\n")
    w("The base condition g = l_b dg/dz (l_b in grain diameters; 0 is the g = 0 base above, inf a zero gradient, "
      "which never stops) lets the rough base carry fluidity, as the DEM's does (g/g_loc = "
      f"{min(c['fluidity'][0][1] for c in states):.2f}–{max(c['fluidity'][0][1] for c in states):.2f} in its first "
      "bin). Its stopping height is the core's closed form h_stop = xi atan(xi / l_b), xi = A d / sqrt(mu - mu_s) "
      "(`layerFlowProfile stopping --base-length`, the 1-D layers `non-local-chute --base-fluidity robin`). "
      "A prescribed base fluidity g = c g_loc(base) is not fitted: for any c > 0, g = 0 is no steady state at any "
      "mu > mu_s, so every layer above theta_s flows and there is no h_stop at all, against the DEM's stops at "
      "20.5–24°; c = 0 is the g = 0 base.\n")
    w(f"Joint fit: least squares of the {len(closed)} brackets (ln h at the midpoint, sigma of the bracket as above) "
      f"and the {len(states)} steady surface velocities (relative error, sigma = {100 * VELOCITY_SIGMA:g} %, the goal) "
      f"together; l_b fitted in ln l_b; errors 1 sigma from the Jacobian, scaled by sqrt(chi^2/dof); the layers "
      f"of the fit on {FIT_POINTS} nodes, those of the tables on 4001. mu_s free means etaS of the law itself "
      f"(the local law changes with it). Goals: h_stop within {100 * GOAL_H:g} % of every closed bracket (misfit "
      f"0 inside it, else the distance to its nearer end), surface velocity within {100 * GOAL_U:g} % at every "
      f"steady state.\n")
    w("| fit | A | l_b [d] | mu_s | chi^2 brackets + velocities (dof) | h_stop misfit: worst, within 10 % | "
      "u_s error: r.m.s., worst, within 5 % |")
    w("|---|---|---|---|---|---|---|")
    for J in R["joint"]:
        eu = [s["metrics"]["surfaceError"] for s in J["states"]]
        worstH = max(J["misfit"], key=abs)
        mu = f"{J['etaS']:.4f} ± {J['errEtaS']:.4f}" if J["muSFree"] else f"{J['etaS']:.4f} (etaS)"
        w(f"| (A, l_b{', mu_s' if J['muSFree'] else ''}) | {J['A']:.3f} ± {J['errA']:.3f} | "
          f"{J['lb']:.3f} ± {J['errLb']:.3f} | {mu} | {J['chi2h']:.1f} + {J['chi2u']:.1f} ({J['dof']}) | "
          f"{pct(worstH)}, {sum(abs(x) <= GOAL_H for x in J['misfit'])} of {len(closed)} | "
          f"{100 * math.sqrt(statistics.mean(e * e for e in eu)):.1f} %, {pct(max(eu, key=abs))}, "
          f"{sum(abs(e) <= GOAL_U for e in eu)} of {len(eu)} |")
    for J in R["joint"]:
        if J["atBound"]:
            w(f"\nThe (A, l_b{', mu_s' if J['muSFree'] else ''}) fit ends at the bound of {', '.join(J['atBound'])} "
              f"(A <= 8, l_b <= 100 d): the cost falls along A, l_b -> inf, where h_stop -> xi^2 / l_b = A^2 d^2 / "
              f"(l_b (mu - mu_s)) fixes only A^2 / l_b and the fluidity becomes uniform across the layer, so its "
              f"errors are not meaningful; its velocities are still {100 * math.sqrt(J['chi2u'] / len(states)) * VELOCITY_SIGMA:.0f} % "
              f"r.m.s. off.")
    w("\n| theta | DEM h_stop bracket [d] | " + " | ".join(
        f"h_stop, (A, l_b{', mu_s' if J['muSFree'] else ''}) fit [d] (misfit)" for J in R["joint"]) + " |")
    w("|---|---|" + "---|" * len(R["joint"]))
    for i, (a, lo, hi) in enumerate(closed):
        w(f"| {a:g} | {lo:.2f}–{hi:.2f} | " + " | ".join(
            f"{J['hStop'][i]:.2f} ({pct(J['misfit'][i])})" for J in R["joint"]) + " |")
    w("\n| h | theta | DEM u_s | " + " | ".join(
        f"(A, l_b{', mu_s' if J['muSFree'] else ''}): u_s, error, L2, h/h_stop" for J in R["joint"]) + " |")
    w("|---|---|---|" + "---|" * len(R["joint"]))
    for i, c in enumerate(states):
        w(f"| {c['h']} | {c['angle']} | {c['summary']['results']['surface_velocity']:.3g} | " + " | ".join(
            f"{J['states'][i]['metrics']['surface']:.3g}, {pct(J['states'][i]['metrics']['surfaceError'])}, "
            f"{100 * J['states'][i]['metrics']['L2']:.1f} %, {J['states'][i]['hOverHStop']:.2f}"
            for J in R["joint"]) + " |")
    w("\n**The trade-off at fixed l_b** (mu_s = etaS): A fitted to the brackets alone and the velocities it "
      "gives; A fitted to the velocities alone (least squares of the relative errors) and the h_stop it gives "
      "(geometric mean of model over bracket midpoint).\n")
    w("| l_b [d] | A (brackets) | chi^2 brackets | u_s r.m.s. error at it | worst u_s error at it | "
      "A (velocities) | u_s r.m.s. error at it | u_s within 5 % at it | h_stop model / DEM at it |")
    w("|---|---|---|---|---|---|---|---|---|")
    for t in R["tradeoff"]:
        w(f"| {t['lb']:g} | {t['Ah']:.3f} | {t['chi2h']:.1f} | {100 * t['rmsAtAh']:.1f} % | {pct(t['worstAtAh'])} | "
          f"{t['Au']:.3f} | {100 * t['rmsU']:.1f} % | {t['withinU']} of {len(states)} | {t['hRatioAtAu']:.2f} |")
    w("\n**Just above h_stop.** The DEM's lowest flowing layer at each angle with a closed bracket (one bisection "
      "step above a layer that stopped) against the 1-D layers at the same height and angle (r = "
      f"{rMean:.3f}): surface velocity [sqrt(g d)] and the model's h/h_stop.\n")
    names = ["g = 0, A = %.3f" % R["A0"]] + [
        f"robin (A, l_b{', mu_s' if J['muSFree'] else ''})" for J in R["joint"]]
    w("| theta | DEM bracket [d] | flowing layer h [d] | DEM u_s | " + " | ".join(
        f"{n}: u_s (h/h_stop)" for n in names) + " | robin (A, l_b): u_s at 1.02, 1.15 h_stop | local law: u_s "
      f"(DEM / it) | A = {R['Avelocity']:.3f} (the velocities'): u_s (DEM / it) |")
    w("|---|---|---|---|" + "---|" * (len(names) + 3))
    for x in R["near"]:
        w(f"| {x['angle']:g} | {x['lo']:.2f}–{x['hi']:.2f} | {x['height']:.2f} | {x['us']:.3g} | " + " | ".join(
            f"{m['us']:.3g} ({m['hOverHStop']:.2f})" for m in x["model"]) + " | "
          + ", ".join(f"{u:.3g}" for u in x["branch"])
          + f" | {x['local']:.3g} ({x['us'] / x['local']:.2f}) | {x['velocityFit']:.3g} ({x['us'] / x['velocityFit']:.2f}) |")
    toLocal = [x["us"] / x["local"] for x in R["near"]]
    toFit = [x["us"] / x["velocityFit"] for x in R["near"]]
    w(f"\nOne bisection step above h_stop the DEM's layers flow at {min(toLocal):.2f}–{max(toLocal):.2f} of the local "
      f"law's surface velocity and at {min(toFit):.2f}–{max(toFit):.2f} of the non-local layer's at the velocities' "
      f"A = {R['Avelocity']:.3f} (whose own h_stop is far lower): down to its h_stop the DEM keeps a finite fraction "
      "of the speeds of the laws that fit its flowing states, and then stops, rather than slowing to rest along a "
      "branch.\n")
    ok = [all(abs(x) <= GOAL_H for x in J["misfit"]) and
          all(abs(s["metrics"]["surfaceError"]) <= GOAL_U for s in J["states"]) for J in R["joint"]]
    best = min(R["tradeoff"], key=lambda t: t["rmsAtAh"])
    if any(ok):
        J = R["joint"][ok.index(True)]
        w(f"\n**Answer: the robin base meets both goals** at A = {J['A']:.3f}, l_b = {J['lb']:.3f} d, "
          f"mu_s = {J['etaS']:.4f}.\n")
        return
    w(f"\n**Answer: no base condition of this family meets both goals.** "
      f"Along the brackets' valley (A fitted to h_stop at each l_b) the steady surface velocities are at best "
      f"{100 * best['rmsAtAh']:.0f} % r.m.s. too far (l_b = {best['lb']:g} d), and the velocities alone want an A "
      f"at which h_stop is {min(t['hRatioAtAu'] for t in R['tradeoff']):.2f}–"
      f"{max(t['hRatioAtAu'] for t in R['tradeoff']):.2f} of the DEM's, whatever l_b. A longer l_b puts fluidity at "
      "the base but lowers h_stop (~ (pi/2) xi - l_b), which a larger A must restore, and the larger A lowers the "
      "fluidity throughout the layer again. The lowest flowing DEM layers show why: one bisection step above "
      f"h_stop they flow at u_s = {min(x['us'] for x in R['near']):.2f}–{max(x['us'] for x in R['near']):.2f} "
      "sqrt(g d) (Pouliquen's rule, too, has u/sqrt(g h) = beta > 0 at "
      "h = h_stop), while the model's flowing branch grows from u = 0 at h_stop (its bifurcation is continuous: "
      "the source g (mu - etaG) with etaG increasing in g), for every base condition, which moves only the "
      "threshold. A base condition cannot make that transition discontinuous; the model (a rate-weakening "
      "etaG near rest, i.e. hysteresis h_start > h_stop, or a fluidity length that differs between the stopping "
      "threshold and the flowing bulk) would have to change.\n")


def plots(b, P, F, rMean, states, consts, R):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.8))
    for a, x in b.items():
        lo = x["stop"] if x["stop"] is not None else 1.0
        hi = x["flow"] if x["flow"] is not None else 80.0
        ax[0].plot([a, a], [lo, hi], "k-", lw=3, solid_capstyle="butt")
        if x["stop"] is not None:
            ax[0].plot(a, x["stop"], "rv", ms=7)
        if x["flow"] is not None:
            ax[0].plot(a, x["flow"], "g^", ms=7)
    grid = np.linspace(min(b) - 0.7, max(b) + 0.7, 200)
    hm, _ = stopping(consts, F["A"], rMean, angles=list(grid))
    hm = [h if math.isfinite(h) else np.nan for h in hm]
    ax[0].plot(grid, hm, "b-", label=f"1-D non-local, A = {F['A']:.2f} (mu_s = etaS, r = {rMean:.3f})")
    for J, style in zip(R["joint"], ("c-.", "g:")):
        hj, _ = stopping(J["consts"], J["A"], rMean, angles=list(grid), baseLength=J["lb"])
        ax[0].plot(grid, [h if math.isfinite(h) else np.nan for h in hj], style,
                   label=f"robin base, joint fit: A = {J['A']:.2f}, l_b = {J['lb']:.2f} d, mu_s = {J['etaS']:.3f}")
    if P:
        ax[0].plot(grid, np.where(np.tan(np.radians(grid)) > P["x"][1], pouliquen(grid, *P["x"]), np.nan), "m--",
                   label=f"Pouliquen fit, A_P = {P['x'][0]:.2f}")
    ax[0].plot([], [], "rv", label="DEM: stops")
    ax[0].plot([], [], "g^", label="DEM: flows")
    ax[0].set_yscale("log")
    ax[0].set_ylim(1.5, 80)
    ax[0].set_xlabel("theta [deg]")
    ax[0].set_ylabel("h_stop [d] (mass height)")
    ax[0].legend(fontsize=8)
    ax[0].set_title("h_stop(theta): DEM brackets and the models")
    frD = [c["meanVelocity"] / math.sqrt(c["height"]) for c in states]
    xD = [c["height"] / c["hStopDEM"] for c in states]
    frM = [c["nonLocal"]["mean"] / V / math.sqrt(c["height"]) for c in states]
    xM = [c["height"] / c["hStopModel"] for c in states]
    ax[1].plot(xD, frD, "ko", label="DEM (h_stop of the Pouliquen fit)")
    ax[1].plot(xM, frM, "bs", mfc="none", label="1-D non-local (its own h_stop)")
    xs = np.linspace(0, max(xD + xM) * 1.05, 10)
    ax[1].plot(xs, 0.136 * xs, "k:", label="Pouliquen's beta = 0.136")
    ax[1].set_xlabel("h / h_stop(theta)")
    ax[1].set_ylabel("u_mean / sqrt(g h)")
    ax[1].legend(fontsize=8)
    ax[1].set_title("Flow rule")
    fig.tight_layout()
    fig.savefig(os.path.join(here, "hstop.png"), dpi=110)
    plt.close(fig)

    def profile(axp, c):
        z0 = c["z0"]
        axp.plot([row["u"] for row in c["profiles"] if row["phi"] > 0.05],
                 [row["z"] - z0 for row in c["profiles"] if row["phi"] > 0.05], "ko", ms=3, label="DEM")
        for name, style, label in (("local", "r--", "local"), ("nonLocal", "b-", f"non-local A = {F['A']:.2f} (h_stop)"),
                                   ("velocityFit", "c:", f"non-local A = {F['Avelocity']:.2f} (velocities)")):
            axp.plot([u / V for u in c[name]["u"]], [z / D for z in c[name]["z"]], style, label=label)
        J = R["joint"][0]
        e = J["states"][states.index(c)]["entry"]
        axp.plot([u / V for u in e["u"]], [z / D for z in e["z"]], "g-.",
                 label=f"robin A = {J['A']:.2f}, l_b = {J['lb']:.2f} d (joint)")
        axp.set_xlabel("u [sqrt(g d)]")

    def fluidity(axp, c):
        axp.plot([g for _, g in c["fluidity"]], [z for z, _ in c["fluidity"]], "ko", ms=4, label="DEM")
        axp.plot(c["nonLocal"]["gRatio"], [z / D for z in c["nonLocal"]["z"]], "b-",
                 label=f"1-D non-local, A = {F['A']:.2f}")
        J = R["joint"][0]
        e = J["states"][states.index(c)]["entry"]
        axp.plot(e["gRatio"], [z / D for z in e["z"]], "g-.", label=f"robin A = {J['A']:.2f}, l_b = {J['lb']:.2f} d")
        axp.axvline(1.0, color="r", ls="--", label="local law")
        axp.set_xlim(0, 3.5)
        axp.set_xlabel("g / g_loc")

    for name, draw in (("profiles.png", profile), ("fluidity.png", fluidity)):
        fig, axes = plt.subplots(2, 4, figsize=(14, 7))
        for axp, c in zip(axes.flat, states):
            draw(axp, c)
            axp.set_title(f"h = {c['h']}, theta = {c['angle']}°", fontsize=9)
            axp.set_ylabel("z above the base [d]")
        axes.flat[0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(here, name), dpi=100)
        plt.close(fig)


if __name__ == "__main__":
    main()
