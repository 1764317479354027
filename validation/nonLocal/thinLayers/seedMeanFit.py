#!/usr/bin/python3
"""Does the DEM's seed-to-seed spread move the calibration? (validation/nonLocal/thinLayers; ./run --refit)

The calibration (../results.md) fitted the amplitude by stress (A, A_rest, sigma_A at mu_s = etaS) to the DEM's
stop/flow brackets and the chain's 8 steady chutes, one DEM run (seed 1) each. dem/ holds two more seeds of each
of those 8 (10 x 10 d box, the chain's run length). Here the same fit (amplitude.fit: the same brackets, weights,
start grid and bounds) is repeated with each state's surface velocity, mass height and bulk phi replaced by the
mean over its seeds; once over the 8 states, once over those at least one seed finds steady. Writes
seedMeanFit.md: the constants against the calibration's, h_stop at the brackets, and every state's u_s against
the seeds' mean. Every model number comes from layerFlowProfile (the core).
"""

import csv
import json
import math
import os
import statistics
import sys
import time

import report  # noqa: E402  (this folder: the DEM states and replicas)

an, amplitude = report.an, report.amplitude


def seed_means(S, replicas):
    """The fit's inputs (an.state_inputs' fields) of the chain's states, each the mean over its seeds in the
    10 x 10 d box at the chain's run length, with the seeds' u_s."""
    out = []
    for c in S:
        if c["heldOut"]:
            continue
        runs = report.seed_runs(c, replicas)
        out.append(dict(h=int(c["hNominal"]), angle=int(c["angle"]), ratio=c["ratio"],
                        height=statistics.mean(x["height"] for x in runs),
                        rho=statistics.mean(x["rho"] for x in runs), us=statistics.mean(x["us"] for x in runs),
                        seeds=[x["us"] for x in runs], seed1=c["us"], steady=[x["steady"] for x in runs]))
    return out


def calibrated(calibration):
    """The calibration's fit by stress at mu_s = etaS (without h_start) as amplitude.fit returns it."""
    F = next(f for f in calibration["flowDependent"]
             if f.get("amplitudeStress", 0.0) > 0 and not f["etaSFree"] and not f.get("withStart"))
    return dict(A=F["amplitude"], resting=F["restingAmplitude"], IA=1.0, stress=F["amplitudeStress"], muSFree=False,
                byStress=True, consts=dict(an.constants(), etaS=F["etaS"]), chi2=math.nan, errA=math.nan,
                errRest=math.nan, errStress=math.nan)


def with_error(v, e):
    """A fitted constant with its error (the calibration's row, rebuilt from calibration.json, has none)."""
    return f"{v:.4g} ± {e:.2g}" if math.isfinite(e) else f"{v:.4g}"


def constants_table(w, named, against):
    """The fits' constants with their errors and their h_stop and u_s summaries (u_s against `against`)."""
    pct, rms = report.pct, report.rms
    w("| constants | A | A_rest | sigma_A / (rho_s g d) | h_stop: worst misfit, within 10 % | "
      f"u_s against {against}: r.m.s., worst, within 5 % |")
    w("|---|---|---|---|---|---|")
    for label, F in named:
        worstH = max(F["misfit"], key=abs)
        worstU = max(F["uErr"], key=abs)
        w(f"| {label} | {with_error(F['A'], F['errA'])} | {with_error(F['resting'], F['errRest'])} | "
          f"{with_error(F['stress'] / amplitude.STRESS_UNIT, F['errStress'] / amplitude.STRESS_UNIT)} | "
          f"{pct(worstH)}, {sum(abs(m) <= an.GOAL_H for m in F['misfit'])} of {len(F['misfit'])} | "
          f"{100 * rms(F['uErr']):.1f} %, {pct(worstU)}, {sum(abs(e) <= an.GOAL_U for e in F['uErr'])} of "
          f"{len(F['uErr'])} |")
    w("")


def main():
    started = time.time()
    calibration = json.load(open(os.path.join(report.nonLocalDir, "calibration.json")))
    S, replicas = report.states(calibration)
    inputs = seed_means(S, replicas)
    if any(len(x["seeds"]) < 2 for x in inputs):
        raise SystemExit("seedMeanFit: a chain state has no replica in dem/: run ./run first")
    rows = list(csv.DictReader(open(os.path.join(report.nonLocalDir, "dem", "hstop.csv"))))
    b = an.brackets(rows)
    closed = an.closed_brackets(b)
    rMean = calibration["normalStressRatio"]
    consts = an.constants()
    steadyInputs = [x for x in inputs if any(x["steady"])]
    print(f"seedMeanFit: two fits of (A, A_rest, sigma_A), 8 and {len(steadyInputs)} states, one after the other "
          "(each runs its layers on every CPU)", file=sys.stderr, flush=True)
    fits = [amplitude.fit(consts, rMean, closed, chosen, False, (), True) for chosen in (inputs, steadyInputs)]
    near = an.near_threshold(rows, b, rMean)
    named = [("the calibration (seed 1)", calibrated(calibration)),
             ("refit to the seeds' means, 8 states", fits[0]),
             (f"refit to the seeds' means, the {len(steadyInputs)} with a steady seed", fits[1])]
    for _, F in named:
        amplitude.evaluate(F, rMean, closed, inputs, b, near)
    write(named, inputs, closed, time.time() - started)
    print(f"seedMeanFit: {report.here}/seedMeanFit.md ({time.time() - started:.0f} s)", file=sys.stderr)


def write(named, inputs, closed, seconds):
    pct, rms = report.pct, report.rms
    lines = []
    w = lines.append
    w("# The calibration against the DEM's seed-to-seed spread\n")
    w(f"Written by `validation/nonLocal/thinLayers/run --refit` (`seedMeanFit.py`) on "
      f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {an.machine()} (load average "
      f"{os.getloadavg()[0]:.1f}); {seconds:.0f} s.\n")
    w("The amplitude by stress (mu_s = etaS) fitted as the calibration fits it (the 6 closed h_stop brackets and the "
      "chain's steady surface velocities, relative error, sigma 5 %), with each chain state's u_s, mass height and "
      "bulk phi the mean of its three DEM seeds (10 x 10 d box, the chain's run length; `dem/`) instead of seed 1's. "
      "Errors against the seeds' mean; 1-D layers of 1001 nodes (h_stop: the saddle-node, tolerance 1e-4).\n")
    constants_table(w, named, "the seeds' mean")
    w("| h [d] | theta | DEM u_s: seeds (seed 1 first) | mean, s.d. | " + " | ".join(
        f"{label}: u_s (against the mean; against seed 1)" for label, _ in named) + " |")
    w("|---|---|---|---|" + "---|" * len(named))
    for k, x in enumerate(inputs):
        sd = statistics.stdev(x["seeds"]) / x["us"]
        steady = "" if any(x["steady"]) else " (no seed steady)"
        w(f"| {x['h']} | {x['angle']} | " + ", ".join(f"{u:.3g}" for u in x["seeds"]) + f"{steady} | "
          f"{x['us']:.3g}, {100 * sd:.0f} % | " + " | ".join(
              f"{F['us'][k]:.3g} ({pct(F['uErr'][k])}; {pct(F['us'][k] / x['seed1'] - 1)})" for _, F in named) + " |")
    w("")
    w("| theta | DEM h_stop bracket [d] | " + " | ".join(f"{label}: h_stop (misfit) [d]" for label, _ in named) + " |")
    w("|---|---|" + "---|" * len(named))
    for k, (a, lo, hi) in enumerate(closed):
        w(f"| {a:g} | {lo:.2f}–{hi:.2f} | " + " | ".join(
            f"{F['hStop'][k]:.2f} ({pct(F['misfit'][k])})" for _, F in named) + " |")
    cal, refit = named[0][1], named[1][1]
    change = [refit[q] / cal[q] - 1 for q in ("A", "resting", "stress")]

    def against_seeds(k, x):
        e = [cal["us"][k] / u - 1 for u in x["seeds"]]
        return f"{x['h']} d at {x['angle']}°: {pct(cal['uErr'][k])}, against its seeds {pct(min(e))} … {pct(max(e))}"
    missed = [against_seeds(k, x) for k, x in enumerate(inputs) if abs(cal["uErr"][k]) > an.GOAL_U]
    w(f"\n**Answer.** Fitted to the seeds' means the constants move by {pct(change[0])} (A), {pct(change[1])} "
      f"(A_rest), {pct(change[2])} (sigma_A); against the seeds' means the calibration is "
      f"{100 * rms(cal['uErr']):.1f} % r.m.s., the refit {100 * rms(refit['uErr']):.1f} %. The calibration misses "
      "the seeds' mean by more than 5 % at " + ("; ".join(missed) if missed else "no state") + ".\n")
    path = os.path.join(report.here, "seedMeanFit.md")
    open(path + ".tmp", "w").write("\n".join(lines))
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()
