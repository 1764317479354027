#!/usr/bin/python3
"""Thin and thick steady DEM chutes against the local and non-local 1-D layers (validation/nonLocal/thinLayers;
called by ./run after dem.py): results.md and thinLayers.png.

The DEM states: the chain's 8 steady chutes (validation/demToContinuum/chute/dem; the calibration's fits used
their surface velocities) and this folder's dem/ (not used by any fit: held out). The models, at the constants
of ../calibration.json (written by validation/nonLocal/run --analysis): the local law, the non-local law at the
brackets' A and at the velocities' A, and the flow-dependent amplitude (by I_A and by stress) fitted with mu_s = etaS and with mu_s
free. Every model number comes from layerFlowProfile (the core), never from here.
"""

import glob
import json
import math
import os
import statistics
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
nonLocalDir = os.path.dirname(here)
sys.path.insert(0, nonLocalDir)
import analysis as an  # noqa: E402  (units, the chain, the 1-D layers, the brackets)
import amplitude  # noqa: E402  (the flow-dependent amplitude's options and saddle-node h_stop)

chain, chainReport = an.chain, an.chainReport
D, V = an.D, an.V
POINTS = 1001
GOAL_U, GOAL_L2 = 0.05, 0.05


def load_state(path, ratio, heldOut):
    """One DEM chute as the metrics need it (chain.read_chute: the summary, its bulk bins, the continuum's base z0)
    and the engine's own wall time."""
    c = chain.read_chute(path[:-5])
    summary = c["summary"]
    r, md = summary["results"], summary["metadata"]
    return dict(c, hNominal=summary["input"]["height"], angle=summary["input"]["angle"],
                height=r["height"], rho=chain.RHO_S * r["bulk_phi"], ratio=ratio, us=r["surface_velocity"],
                usErr=r["flux"]["stderr"] / r["flux"]["mean"], steady=r["steady"], steadyFrom=r["steady_from"],
                runTime=summary["input"]["time"], meanVelocity=r["flux"]["mean"] / (r["bulk_phi"] * r["height"]),
                heldOut=heldOut, wall=md["wall_time_s"], seed=md["seed"], box=summary["input"]["length"],
                name=os.path.basename(path)[:-5])


def key(s):
    return s["hNominal"], s["angle"]


def states(calibration):
    """The chain's states (their own r, as in the fits) and the held-out ones (the calibration's mean r), one run
    per state (the chain's; held out: seed 1 in the 10 x 10 d box), and the other runs of those states: the
    replicas."""
    ratios = an.chain_ratios()
    out = []
    for p in sorted(glob.glob(os.path.join(an.chainDir, "dem", "h*a*t*.json"))):
        given = json.load(open(p))["input"]
        out.append(load_state(p, ratios[(int(given["height"]), int(given["angle"]))], False))
    keys = {key(s) for s in out}
    replicas = []
    for p in sorted(glob.glob(os.path.join(here, "dem", "h*a*t*.json"))):
        s = load_state(p, calibration["normalStressRatio"], True)
        if key(s) in keys or s["seed"] != 1 or s["box"] != 10:
            replicas.append(s)
        else:
            out.append(s)
            keys.add(key(s))
    return sorted(out, key=key), sorted(replicas, key=lambda s: (key(s), s["box"], s["seed"], s["runTime"]))


def seed_runs(c, replicas):
    """A state's run and its replicas of the same box and run length: its seeds."""
    return [c] + [x for x in replicas if key(x) == key(c) and x["box"] == c["box"] and x["runTime"] == c["runTime"]]


def models(consts, calibration):
    """(label, constants, A, more options of non-local-chute, the flow-dependent fit or None)."""
    out = [("local", consts, 0.0, (), None),
           (f"A = {calibration['amplitudeBrackets']:.3f} (brackets)", consts, calibration["amplitudeBrackets"], (), None),
           (f"A = {calibration['amplitudeVelocities']:.3f} (velocities)", consts, calibration["amplitudeVelocities"],
            (), None)]
    for F in calibration["flowDependent"]:
        c = dict(consts, etaS=F["etaS"])
        stress = F.get("amplitudeStress", 0.0)
        third = (f"sigma_A {stress / amplitude.STRESS_UNIT:.3g} rho_s g d" if stress > 0 else
                 f"{F['amplitudeInertialNumber']:.3g}")
        label = (f"flow-dependent{' by stress' if stress > 0 else ''}, mu_s {'fitted' if F['etaSFree'] else '= etaS'}"
                 f"{', with h_start' if F.get('withStart') else ''} ({F['amplitude']:.3g}, "
                 f"{F['restingAmplitude']:.3g}, {third})")
        out.append((label, c, F["amplitude"],
                    tuple(amplitude.flow_options((F["restingAmplitude"], F["amplitudeInertialNumber"], stress))), F))
    return out


def compute(S, M, ratio):
    started = time.time()
    for i, s in enumerate(S):
        s["model"] = []
        for label, c, A, opts, _ in M:
            try:
                entry = an.layer(dict(c, _rho=s["rho"]), s["ratio"], s["height"], s["angle"], A, points=POINTS,
                                 model=opts)
                s["model"].append(chainReport.metrics(s, entry, dict(VELOCITY_UNIT=V, D=D)) | dict(mean=entry["mean"]))
            except subprocess.CalledProcessError as e:
                s["model"].append(dict(error=e.stderr.strip().splitlines()[-1] if e.stderr else "failed"))
        done = (i + 1) / len(S)
        eta = (time.time() - started) * (1 - done) / done
        print(f"thinLayers: {i + 1}/{len(S)} states, ETA {eta:.0f} s", file=sys.stderr, flush=True)
    angles = sorted({s["angle"] for s in S})
    H = {}
    for label, c, A, _, F in M:
        flow = None if F is None else (F["restingAmplitude"], F["amplitudeInertialNumber"],
                                       F.get("amplitudeStress", 0.0))
        H[label] = dict(zip(angles, amplitude.model_stopping(c, A, flow, ratio, angles, points=POINTS)))
        print(f"thinLayers: h_stop of {label}", file=sys.stderr, flush=True)
    return H


def rms(v):
    return math.sqrt(statistics.mean(x * x for x in v)) if v else float("nan")


def pct(x):
    return "—" if x is None or not math.isfinite(x) else f"{100 * x:+.1f} %"


def beta(points):
    """Least squares of y = beta x through the origin."""
    return sum(x * y for x, y in points) / sum(x * x for x, _ in points) if points else float("nan")


def write_report(S, replicas, M, H, calibration, P):
    lines = []
    w = lines.append
    load = os.getloadavg()[0]
    w("# Thin and thick steady DEM chutes: local and non-local 1-D layers\n")
    w(f"Written by `validation/nonLocal/thinLayers/run` (`--report`: from the committed `dem/`) on "
      f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {an.machine()} (load average {load:.1f}); DEM runs one "
      f"thread each, two at a time, nice 10.\n")
    w("**Question.** The calibration (`../results.md`) fitted its constants to the DEM's stop/flow brackets and the "
      "chain's 8 steady chutes (h = 10 d at 24–26°, 20 d at 21–25°). Do the fitted models predict steady layers they "
      "were not fitted to: thinner (6 d), in between (15 d), thicker (30 d), and the 10 d layer closer to its "
      "h_stop? And which model does a chute need?\n")
    held = [s for s in S if s["heldOut"]]
    w(f"**Set-up.** DEM: `granularChute` at the chain's contact law and options (Hooke, mu = 0.5, e = 0.88313, packing "
      f"base, 10 x 10 d box, bins of 1 d), run lengths as the chain's (200 sqrt(d/g) at h <= 10 d, 300 at 15–30 d), "
      f"surface velocity and bulk profile averaged over the steady window (`steady_from` to the end). The {len(held)} "
      f"held-out states (`dem/`, `dem.py`) use the calibration's mean normal-stress ratio r = "
      f"{calibration['normalStressRatio']:.3f} (eta against sigma_zz; the chain's 8 their own r from simple shear at "
      f"their bulk state, as in the fits). 1-D layers: `layerFlowProfile non-local-chute` on {POINTS} nodes at the "
      f"chain's fitted constants (validation/demToContinuum/chute/fit), layer height = the DEM's mass height, "
      f"rho = rhoS x its bulk phi, g = 0 at the base; constants of the models from `../calibration.json`. Metrics "
      f"as the chain's: u_s error against the DEM's, L2 = r.m.s. of u_model - u_DEM over the bulk bins (2 d above "
      f"the base to 2 d below the surface) over the DEM's u_s. DEM ±: the standard error of its flux (block "
      f"averages) over its mean.\n")

    w("## Surface velocity, each state\n")
    w("u_s in sqrt(g d); error against the DEM; 'fit' marks the chain's states the calibration used.\n")
    w("| h [d] | theta | mass h [d] | state | DEM u_s | ± | " + " | ".join(m[0] for m in M) + " |")
    w("|---|---|---|---|---|---|" + "---|" * len(M))
    for s in S:
        cells = []
        for m in s["model"]:
            cells.append("fails" if "error" in m else f"{m['surface']:.3g} ({pct(m['surfaceError'])})")
        tag = "held out" if s["heldOut"] else "fit"
        if not s["steady"]:
            tag += ", not steady"
        w(f"| {s['hNominal']:g} | {s['angle']:g} | {s['height']:.2f} | {tag} | {s['us']:.3g} | "
          f"{100 * s['usErr']:.1f} % | " + " | ".join(cells) + " |")
    w("")

    w("## Summary per model\n")
    w("Surface velocity (goal: within 5 % of the DEM at every steady state) and bulk profile L2 (goal: within 5 % of "
      "u_s), over the fitted states, the held-out ones and all.\n")
    w("| model | u_s r.m.s.: fit / held out / all | u_s worst (state) | u_s within 5 %: fit / held out | "
      "steady states only: u_s r.m.s., within 5 % | L2 r.m.s. all | L2 within 5 % |")
    w("|---|---|---|---|---|---|---|")
    for j, m in enumerate(M):
        ok = [s for s in S if "error" not in s["model"][j]]
        err = {k: [s["model"][j]["surfaceError"] for s in ok if s["heldOut"] == k] for k in (False, True)}
        allErr = err[False] + err[True]
        worst = max(ok, key=lambda s: abs(s["model"][j]["surfaceError"]))
        within = {k: sum(abs(e) <= GOAL_U for e in err[k]) for k in err}
        L2 = [s["model"][j]["L2"] for s in ok]
        steady = [s["model"][j]["surfaceError"] for s in ok if s["steady"]]
        fails = len(S) - len(ok)
        w(f"| {m[0]} | {100 * rms(err[False]):.1f} / {100 * rms(err[True]):.1f} / {100 * rms(allErr):.1f} % | "
          f"{pct(worst['model'][j]['surfaceError'])} ({worst['hNominal']:g} d, {worst['angle']:g}°) | "
          f"{within[False]} of {len(err[False])} / {within[True]} of {len(err[True])} | {100 * rms(steady):.1f} %, "
          f"{sum(abs(e) <= GOAL_U for e in steady)} of {len(steady)} | {100 * rms(L2):.1f} % | "
          f"{sum(x <= GOAL_L2 for x in L2)} of {len(L2)}" + (f" ({fails} fail)" if fails else "") + " |")
    w("")

    if replicas:
        w("## The DEM's own spread: replicas\n")
        w("A state of the tables above run again: with another seed (base packing and initial gas), shorter, or in "
          "a box of 20 x 20 d (4 x the grains); u_s over each run's steady window (the second half where none is "
          "found: 'not steady'). The goal of 5 % is only meaningful where the DEM's own u_s is reproducible to "
          "better than that.\n")
        w("| h [d] | theta | the tables' run: seed, box [d], length, steady from, u_s | replica: seed, box [d], "
          "length, steady from, u_s | replica / the tables' run - 1 |")
        w("|---|---|---|---|---|")

        def run(x):
            return (f"{x['seed']}, {x['box']:g}, {x['runTime']:g}, {x['steadyFrom']:.0f}, {x['us']:.3g}"
                    f"{'' if x['steady'] else ' (not steady)'}")
        for x in replicas:
            c = next(s for s in S if key(s) == key(x))
            w(f"| {x['hNominal']:g} | {x['angle']:g} | {run(c)} | {run(x)} | {pct(x['us'] / c['us'] - 1)} |")
        w("")
        # Per state with more seeds: the 10 x 10 d box's runs of the tables' length, their mean and spread, and
        # each model's u_s (at the tables' run's mass height and phi) against that mean.
        ensembles = []
        for c in S:
            runs = seed_runs(c, replicas)
            if len(runs) > 1:
                wide = [x["us"] for x in replicas if key(x) == key(c) and x["box"] != c["box"]]
                ensembles.append((c, [x["us"] for x in runs], wide))
        if ensembles:
            w("Seeds in the 10 x 10 d box (the runs of the tables' length): their mean u_s and standard deviation, "
              "the 20 x 20 d box's u_s where run, and each model against that mean (its u_s from the table above).\n")
            w("| h [d] | theta | seeds | DEM u_s: mean, s.d. | 20 x 20 d box | " + " | ".join(m[0] for m in M) + " |")
            w("|---|---|---|---|---|" + "---|" * len(M))
            for c, us, wide in ensembles:
                mean = statistics.mean(us)
                cells = ["fails" if "error" in e else pct(e["surface"] / mean - 1) for e in c["model"]]
                w(f"| {c['hNominal']:g} | {c['angle']:g} | {len(us)} | {mean:.3g}, {statistics.stdev(us) / mean:.0%} | "
                  + (", ".join(f"{u:.3g}" for u in wide) or "—") + " | " + " | ".join(cells) + " |")
            w("")
            boxed = [(c, statistics.mean(us), wide[0]) for c, us, wide in ensembles if wide]
            if boxed:
                w("The same models against the 20 x 20 d box's run (one seed; the model at the 10 d box's mass height "
                  "and phi).\n")
                w("| h [d] | theta | 20 x 20 d box u_s | its seeds' mean in the 10 d box | " +
                  " | ".join(m[0] for m in M) + " |")
                w("|---|---|---|---|" + "---|" * len(M))
                for c, mean, wide in boxed:
                    cells = ["fails" if "error" in e else pct(e["surface"] / wide - 1) for e in c["model"]]
                    w(f"| {c['hNominal']:g} | {c['angle']:g} | {wide:.3g} | {pct(wide / mean - 1)} | "
                      + " | ".join(cells) + " |")
                w("")

    w("## Pouliquen's flow rule over all states\n")
    w("u_mean/sqrt(g h) against h/h_stop(theta): the DEM with h_stop from Pouliquen's form fitted to its brackets "
      "(`../results.md`); each non-local model with its own h_stop (closed form, or the saddle-node of the "
      "flow-dependent amplitude). beta: least squares through the origin.\n")
    w("| h [d] | theta | DEM h/h_stop | DEM u/sqrt(g h) | " + " | ".join(f"{m[0]}: h/h_stop, u/sqrt(g h)"
                                                             for m in M[1:]) + " |")
    w("|---|---|---|---|" + "---|" * (len(M) - 1))
    flow = {m[0]: [] for m in M}
    for s in S:
        hs = float(an.pouliquen(s["angle"], *P)) if P else float("nan")
        x, y = s["height"] / hs, s["meanVelocity"] / math.sqrt(s["height"])
        flow["DEM"] = flow.get("DEM", []) + [(x, y)]
        cells = []
        for j, m in enumerate(M[1:], start=1):
            e = s["model"][j]
            hm = H[m[0]][s["angle"]]
            if "error" in e or not math.isfinite(hm) or hm <= 0:
                cells.append("—")
                continue
            xm, ym = s["height"] / hm, e["mean"] / V / math.sqrt(s["height"])
            flow[m[0]].append((xm, ym))
            cells.append(f"{xm:.2f}, {ym:.3f}")
        w(f"| {s['hNominal']:g} | {s['angle']:g} | {x:.2f} | {y:.3f} | " + " | ".join(cells) + " |")
    w("")
    w("beta: DEM " + f"{beta(flow['DEM']):.3f}" + "".join(f"; {m[0]} {beta(flow[m[0]]):.3f}" for m in M[1:]) +
      " (Pouliquen 1999, glass beads: 0.136).\n")
    wall = sum(s["wall"] for s in held + replicas)
    each = ", ".join(f"{s['name']}: {s['wall']:.0f} s" for s in held + replicas)
    w(f"DEM cost of this folder's runs: {wall:.0f} s of the engine's own wall time in all, one thread each, two "
      f"at a time beside other jobs ({each}).\n")
    w("![u_s: model against DEM; the flow rule](thinLayers.png)\n")
    with open(os.path.join(here, "results.md.tmp"), "w") as f:
        f.write("\n".join(lines))
    os.replace(os.path.join(here, "results.md.tmp"), os.path.join(here, "results.md"))
    return flow


def plot(S, M, flow):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(12, 5))
    marks = ["s", "v", "^", "o", "D"]
    top = max(s["us"] for s in S) * 1.15
    ax[0].plot([0, top], [0, top], "k-", lw=0.8)
    ax[0].fill_between([0, top], [0, 0.95 * top], [0, 1.05 * top], color="0.85", label="within 5 %")
    for j, m in enumerate(M):
        for heldOut, fill in ((False, "none"), (True, None)):
            pts = [(s["us"], s["model"][j]["surface"]) for s in S if s["heldOut"] == heldOut and "error" not in s["model"][j]]
            ax[0].plot([p[0] for p in pts], [p[1] for p in pts], marks[j % len(marks)], color=f"C{j}",
                       mfc=fill if fill else f"C{j}", label=m[0] if heldOut else None)
    ax[0].set_xscale("log")
    ax[0].set_yscale("log")
    ax[0].set_xlabel("DEM u_s [sqrt(g d)]")
    ax[0].set_ylabel("model u_s [sqrt(g d)]")
    ax[0].set_title("surface velocity (filled: held out, open: fitted)")
    ax[0].legend(fontsize=7)
    ax[1].plot([p[0] for p in flow["DEM"]], [p[1] for p in flow["DEM"]], "k*", ms=9, label="DEM")
    for j, m in enumerate(M[1:], start=1):
        ax[1].plot([p[0] for p in flow[m[0]]], [p[1] for p in flow[m[0]]], marks[j % len(marks)], color=f"C{j}",
                   label=m[0])
    ax[1].set_xlabel("h / h_stop(theta)")
    ax[1].set_ylabel("u_mean / sqrt(g h)")
    ax[1].set_title("Pouliquen's flow rule")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(here, "thinLayers.png.tmp.png"), dpi=110)
    os.replace(os.path.join(here, "thinLayers.png.tmp.png"), os.path.join(here, "thinLayers.png"))


def main():
    path = os.path.join(nonLocalDir, "calibration.json")
    if not os.path.exists(path):
        raise SystemExit(f"thinLayers: {path} is missing: run validation/nonLocal/run --analysis first")
    calibration = json.load(open(path))
    consts = an.constants()
    S, replicas = states(calibration)
    M = models(consts, calibration)
    H = compute(S, M, calibration["normalStressRatio"])
    p = calibration["pouliquen"]
    P = (p["A_P"], p["tanTheta1"], p["tanTheta2"]) if p else None
    flow = write_report(S, replicas, M, H, calibration, P)
    plot(S, M, flow)
    print(f"thinLayers: {here}/results.md, thinLayers.png", file=sys.stderr)


if __name__ == "__main__":
    main()
