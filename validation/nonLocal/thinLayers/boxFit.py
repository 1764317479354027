#!/usr/bin/python3
"""Does the DEM's 10 x 10 d box set the calibration? (validation/nonLocal/thinLayers; ./run --box-refit)

The calibration (../results.md) fitted the amplitude by stress (A, A_rest, sigma_A at mu_s = etaS) to stop/flow
brackets and the chain's 8 steady chutes, all in the 10 x 10 d box. Here the same fit (amplitude.fit: weights, start
grid, bounds) is repeated with the 20 x 20 d box's DEM: each chain state's surface velocity, mass height and bulk
phi from its 20 d box run (dem/, seed 1, the chain's run length) and the brackets that the 20 d box's lowering
trials (../dem/hstop-box20.csv, validation/nonLocal/run --box) closed (an angle it has not closed is left out: the
10 d box's brackets lie above the larger box's wherever both are known). Writes boxFit.md: the constants against
the calibration's, h_stop against the brackets of both boxes, every state's u_s against its 20 d box run. Every
model number comes from layerFlowProfile (the core).
"""

import csv
import json
import os
import sys
import time

import report  # noqa: E402  (this folder: the DEM states and replicas)
import seedMeanFit  # noqa: E402  (the calibration's fit as amplitude.fit returns it)

an, amplitude = report.an, report.amplitude
BOX = 20.0


def box_inputs(S, replicas):
    """The fit's inputs of the chain's states from their BOX x BOX d run (seed 1, the chain's run length), with the
    10 d box's seed-1 u_s beside."""
    out = []
    for c in S:
        if c["heldOut"]:
            continue
        wide = [x for x in replicas if report.key(x) == report.key(c) and x["box"] == BOX and x["seed"] == 1
                and x["runTime"] == c["runTime"]]
        if not wide:
            raise SystemExit(f"boxFit: no {BOX:g} d box run of h = {c['hNominal']:g} d at {c['angle']:g} deg in dem/: "
                             "run ./run first")
        x = wide[0]
        out.append(dict(h=int(c["hNominal"]), angle=int(c["angle"]), ratio=c["ratio"], height=x["height"],
                        rho=x["rho"], us=x["us"], steady=x["steady"], narrow=c["us"]))
    return out


def table(name):
    path = os.path.join(report.nonLocalDir, "dem", name)
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def main():
    started = time.time()
    calibration = json.load(open(os.path.join(report.nonLocalDir, "calibration.json")))
    S, replicas = report.states(calibration)
    inputs = box_inputs(S, replicas)
    narrow, wide = table("hstop.csv"), table(f"hstop-box{BOX:g}.csv")
    b = an.brackets(wide)
    closed = an.closed_brackets(b)
    if len(closed) < 3:
        raise SystemExit(f"boxFit: {len(closed)} closed brackets in ../dem/hstop-box{BOX:g}.csv (3 parameters): run "
                         "../run --box first")
    rMean = calibration["normalStressRatio"]
    consts = an.constants()
    print(f"boxFit: (A, A_rest, sigma_A) to {len(closed)} brackets and {len(inputs)} surface velocities of the "
          f"{BOX:g} d box", file=sys.stderr, flush=True)
    fit = amplitude.fit(consts, rMean, closed, inputs, False, (), True)
    near = an.near_threshold(wide, b, rMean)
    named = [("the calibration (10 d box)", seedMeanFit.calibrated(calibration)),
             (f"refit to the {BOX:g} d box", fit)]
    for _, F in named:
        amplitude.evaluate(F, rMean, closed, inputs, b, near)
    write(named, inputs, closed, an.brackets(narrow), time.time() - started)
    print(f"boxFit: {report.here}/boxFit.md ({time.time() - started:.0f} s)", file=sys.stderr)


def write(named, inputs, closed, narrowB, seconds):
    pct, rms = report.pct, report.rms
    lines = []
    w = lines.append
    w(f"# The calibration against a DEM box of {BOX:g} x {BOX:g} d\n")
    w(f"Written by `validation/nonLocal/thinLayers/run --box-refit` (`boxFit.py`) on "
      f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {an.machine()} (load average "
      f"{os.getloadavg()[0]:.1f}); {seconds:.0f} s.\n")
    w(f"The amplitude by stress (mu_s = etaS) fitted as the calibration fits it (closed h_stop brackets and the chain's "
      f"steady surface velocities, relative error, sigma 5 %), with the DEM of a {BOX:g} x {BOX:g} d box (4 x the "
      f"grains): each chain state's u_s, mass height and bulk phi from its run in that box (seed 1, `dem/`), and the "
      f"brackets that box's lowering trials closed (`../dem/hstop-box{BOX:g}.csv`, at "
      + ", ".join(f"{a:g}" for a, _, _ in closed) + f" deg). Errors against the {BOX:g} d box; 1-D layers of 1001 nodes "
      "(h_stop: the saddle-node, tolerance 1e-4).\n")
    seedMeanFit.constants_table(w, named, "the box")
    w(f"| h [d] | theta | DEM u_s: {BOX:g} d box (10 d box, seed 1) | " + " | ".join(
        f"{label}: u_s (against the {BOX:g} d box)" for label, _ in named) + " |")
    w("|---|---|---|" + "---|" * len(named))
    for k, x in enumerate(inputs):
        steady = "" if x["steady"] else ", not steady"
        w(f"| {x['h']} | {x['angle']} | {x['us']:.3g} ({x['narrow']:.3g}; {pct(x['us'] / x['narrow'] - 1)}{steady}) | "
          + " | ".join(f"{F['us'][k]:.3g} ({pct(F['uErr'][k])})" for _, F in named) + " |")
    w("")
    w(f"| theta | {BOX:g} d box bracket [d] | 10 d box bracket [d] | " +
      " | ".join(f"{label}: h_stop (misfit to the {BOX:g} d box) [d]" for label, _ in named) + " |")
    w("|---|---|---|" + "---|" * len(named))
    for k, (a, lo, hi) in enumerate(closed):
        w(f"| {a:g} | {lo:.2f}–{hi:.2f} | {an.bracket_text(narrowB.get(a))} | " + " | ".join(
            f"{F['hStop'][k]:.2f} ({pct(F['misfit'][k])})" for _, F in named) + " |")
    cal, refit = named[0][1], named[1][1]
    change = [refit[q] / cal[q] - 1 for q in ("A", "resting", "stress")]
    w(f"\n**Answer.** Fitted to the {BOX:g} d box the constants move by {pct(change[0])} (A), {pct(change[1])} "
      f"(A_rest), {pct(change[2])} (sigma_A); against that box's surface velocities the calibration is "
      f"{100 * rms(cal['uErr']):.1f} % r.m.s. ({sum(abs(e) <= an.GOAL_U for e in cal['uErr'])} of {len(inputs)} "
      f"within 5 %), the refit {100 * rms(refit['uErr']):.1f} % ({sum(abs(e) <= an.GOAL_U for e in refit['uErr'])} "
      f"of {len(inputs)}), with h_stop within 10 % of {sum(abs(m) <= an.GOAL_H for m in refit['misfit'])} of "
      f"{len(closed)} brackets.\n")
    path = os.path.join(report.here, "boxFit.md")
    open(path + ".tmp", "w").write("\n".join(lines))
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()
