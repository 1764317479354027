#!/usr/bin/python3
"""The chute chain's fit at the silo orifice's states, and the Euler-Euler silo with a fit that
covers them; called by ./run.

The chain's sweep (simple shear at the DEM silo's contact law) spans phi 0.55-0.60, I <= 0.26;
the grains cross the orifice at phi 0.41-0.50, where the fit is an extrapolation. This study
  1. runs simple shear at the orifice's states (phi 0.38-0.53, the chain's DEM settings;
     granularSweep, resumable: results.csv here);
  2. predicts them with the chain's fit (granularFit --validate) and refits the chain's sweep
     with the states at phi >= 0.44 added (the paper's law is written for phi >~ 0.45):
     fit/granularRheologyCoeffs here;
  3. runs tutorials/twoPhaseEulerFoam/silo (cells of 1 d, the tutorial's steps, as
     ../results.md) at D = 16 d with the chain's fit, the extended fit, and each half of it
     (its stress-ratio constants with the chain's pressure law, and the reverse) and with the
     chain's etaS 3 % low (where W is sensitive to eta), and at
     D = 6 d with the chain's and the extended fit; writes results.md.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
silo = os.path.dirname(here)
root = os.path.abspath(os.path.join(here, "..", "..", "..", ".."))
sys.path.insert(0, silo)
sys.path.insert(0, os.path.dirname(silo))
import silo as siloStudy  # noqa: E402
from common import Progress, openfoam_environment, platform_line, read_coefficients, run  # noqa: E402

PHIS = (0.38, 0.41, 0.44, 0.47, 0.50, 0.53)
RATES = (3e-4, 1e-3)
FIT_PHI_MIN = 0.44
RESTITUTION, PARTICLES, STRAIN, TRANSIENT = 0.88313, 1000, 4, 1  # the chute chain's sweep settings
CHAIN_SWEEP = os.path.join(root, "validation", "demToContinuum", "chute", "sweep", "results.csv")
CHAIN_FIT = os.path.join(root, "validation", "demToContinuum", "chute", "fit", "granularRheologyCoeffs")
FIT_ARGS = ["--mu", "0.5", "--hard-rate-max", "3e-4", "--fix-softness"]  # the chain's
STRESS_RATIO = ("etaS", "I0", "alpha1", "beta1")
PRESSURE = ("alphaQS", "alphaInert", "alphaInt")
# (D, variant): the variants' constants are made in main()
RUNS = [(16.0, "chain"), (16.0, "extended"), (16.0, "stressRatio"), (16.0, "pressure"), (16.0, "etaSLow"),
        (6.0, "chain"), (6.0, "extended")]
ETA_S_SCALE = 0.97  # the sensitivity to the quasi-static stress ratio: etaS 3 % low (its fit's error: 0.7 %)
LABELS = {"chain": "the chain's fit", "extended": "the extended fit",
          "stressRatio": "the extended fit's eta, the chain's p", "pressure": "the chain's eta, the extended fit's p",
          "etaSLow": f"the chain's fit, etaS x {ETA_S_SCALE:g}"}


def sweep(bin):
    states = os.path.join(here, "states.csv")
    with open(states + ".tmp", "w") as f:
        f.write("mu,phi,gammaHat\n" + "".join(f"0.5,{p:g},{r:g}\n" for p in PHIS for r in RATES))
    os.replace(states + ".tmp", states)
    subprocess.run(["nice", "-n", "5", os.path.join(bin, "granularSweep"), "--states", states,
                    "-e", str(RESTITUTION), "-N", str(PARTICLES), "--strain", str(STRAIN),
                    f"--engine-args=--transient,{TRANSIENT}", "--jobs", "1",
                    "--engine", os.path.join(bin, "granularShear"), "-o", os.path.join(here, "results.csv")],
                   check=True)


def validate(bin, out, coeffs, name):
    run([os.path.join(bin, "granularFit"), "--validate", os.path.join(here, "results.csv"), "--coeffs", coeffs,
         "--mu", "0.5", "--no-plots", "-o", os.path.join(out, name)], os.path.join(out, name + ".log"))
    return json.load(open(os.path.join(out, name, "validation.json")))["tested"]["states"]


def fits(bin, out):
    """The extended fit and its two halves (each the chain's fit with one law replaced)."""
    inRange = os.path.join(out, f"states-phi{FIT_PHI_MIN:g}.csv")
    with open(os.path.join(here, "results.csv")) as f, open(inRange, "w") as g:
        rows = list(csv.DictReader(f))
        w = csv.DictWriter(g, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(r for r in rows if float(r["phi"]) >= FIT_PHI_MIN - 1e-9)
    fitDir = os.path.join(here, "fit")
    dictionary = os.path.join(fitDir, "granularRheologyCoeffs")
    if not (os.path.exists(dictionary) and os.path.getmtime(dictionary) > os.path.getmtime(os.path.join(here, "results.csv"))):
        run([os.path.join(bin, "granularFit"), CHAIN_SWEEP, inRange] + FIT_ARGS + ["--no-plots", "-o", fitDir],
            os.path.join(out, "fit.log"))
        os.replace(os.path.join(fitDir, "fit.json"), os.path.join(out, "fit.json"))  # kept: dictionary and report
    chain, extended = read_coefficients(CHAIN_FIT), read_coefficients(dictionary)
    files = {"extended": dictionary}
    variants = [(name, dict(chain, **{k: extended[k] for k in taken}), f"the extended fit's {', '.join(taken)}")
                for name, taken in (("stressRatio", STRESS_RATIO), ("pressure", PRESSURE))]
    variants.append(("etaSLow", dict(chain, etaS=ETA_S_SCALE * chain["etaS"]), f"etaS x {ETA_S_SCALE:g}"))
    for name, constants, what in variants:
        files[name] = os.path.join(out, f"{name}.coeffs")
        with open(files[name], "w") as f:
            f.write(f"// the chain's fit with {what}\n")
            f.write("".join(f"{k:<14} {v:.10g};\n" for k, v in constants.items()))
    return files, chain, extended


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--bin", default=os.path.join(root, "platforms", "bin"))
    p.add_argument("--output", default=os.path.join(here, "output"), help="the fits' work (resumable)")
    p.add_argument("--cases", default=os.path.join(silo, "output"), help="OpenFOAM cases, shared with ../run")
    args = p.parse_args()
    os.makedirs(args.output, exist_ok=True)
    steps = [("simple shear at the orifice's states", 90), ("fits", 10)] + \
        [(f"Euler-Euler D = {D:g} d, {LABELS[v]}", 400) for D, v in RUNS]
    progress = Progress(steps)
    progress.begin(steps[0][0])
    sweep(args.bin)
    progress.end()
    progress.begin(steps[1][0])
    files, chain, extended = fits(args.bin, args.output)
    predicted = {name: validate(args.bin, args.output, coeffs, "validate-" + name)
                 for name, coeffs in (("chain", CHAIN_FIT), ("extended", files["extended"]))}
    progress.end()
    env = openfoam_environment(root)
    dem = siloStudy.dem_runs(os.path.join(root, "validation", "demSilo", "runs"))
    caseArgs = argparse.Namespace(dx=1.0, window=(0.15, 0.35), fill_ratio=3.0, fall=20.0)
    runs = {}
    for (D, variant), (name, _) in zip(RUNS, steps[2:]):
        progress.begin(name)
        demW = dem[D]["results"]["W"]["mean"] * siloStudy.RATE_UNIT
        coeffs = None if variant == "chain" else (variant, files[variant])
        runs[(D, variant)] = siloStudy.euler_silo(args.cases, D, float(dem[D]["input"]["width"]),
                                                  demW, caseArgs, env, coeffs=coeffs)
        progress.end()
    write_report(dem, runs, chain, extended, predicted)


def write_report(dem, runs, chain, extended, predicted):
    with open(os.path.join(here, "results.csv")) as f:
        measured = {(round(float(r["phi"]), 4), float(r["gammaHat"])): r for r in csv.DictReader(f)}
    lines = ["# The chain's fit at the silo orifice's states", "",
             f"Written by `validation/demToContinuum/silo/orificeStates/run` on {platform_line()}.", "",
             "Simple shear at the DEM silo's contact law (granularSweep: mu 0.5, e 0.88313, N 1000, strain 4, "
             "the chute chain's settings) at the solid fractions the grains cross the orifice with (DEM: 0.43-0.50, "
             "`../results.md`); the chain's sweep spans 0.55-0.60 (I <= 0.26). Errors: the chain's fit "
             "(`validation/demToContinuum/chute/fit`) against the DEM, `granularFit --validate` (p at the state's phi "
             "and rate; eta at its I; phi inferred from its p and rate).", "",
             "| phi | gammaHat | I | pHat (DEM) | p error | eta (DEM) | eta error | phi inferred - phi | "
             "p error, extended fit | eta error, extended fit | phi inferred - phi, extended fit |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    other = {(round(s["phi"], 4), s["gammaHat"]): s for s in predicted["extended"]}
    for s in sorted(predicted["chain"], key=lambda s: (s["phi"], s["gammaHat"])):
        key = (round(s["phi"], 4), s["gammaHat"])
        e = other[key]
        lines.append(f"| {s['phi']:.2f} | {s['gammaHat']:g} | {float(measured[key]['I']):.3f} | {s['pHat']:.3e} | "
                     f"{100 * s['pError']:+.1f} % | {s['eta']:.4f} | {100 * s['etaError']:+.1f} % | "
                     f"{s['phiError']:+.4f} | {100 * e['pError']:+.1f} % | {100 * e['etaError']:+.1f} % | "
                     f"{e['phiError']:+.4f} |")
    lines += ["", "## The extended fit", "",
              f"`granularFit` (the chain's options) on the chain's sweep and the states at phi >= {FIT_PHI_MIN:g} "
              f"(`fit/`: the dictionary and its report):", "",
              "| constant | the chain's fit | the extended fit | change |", "|---|---:|---:|---:|"]
    for k in PRESSURE + STRESS_RATIO:
        lines.append(f"| {k} | {chain[k]:.4g} | {extended[k]:.4g} | {100 * (extended[k] / chain[k] - 1):+.1f} % |")
    lines += ["", "## The Euler-Euler silo", "",
              "`tutorials/twoPhaseEulerFoam/silo` at the DEM's orifice and width, cells of 1 d, the tutorial's steps "
              "and window (as `../results.md`), with each set of constants. phi and v_z: means over the slot, as there.",
              "", "| D [d] | constants | W [kg/(m s)] | error against the DEM | phi orifice (DEM) | v_z orifice "
              "[sqrt(gd)] (DEM) | CPU s |", "|---:|---|---:|---:|---:|---:|---:|"]
    velocity = math.sqrt(siloStudy.G * siloStudy.D_SI)
    for (D, variant), r in sorted(runs.items()):
        if "W" not in r:
            lines.append(f"| {D:g} | {LABELS[variant]} | failed | | | | {r.get('cpu', 0):.0f} |")
            continue
        phiD = siloStudy.slot_mean(dem[D]["profile"], D, "phi")
        vzD = siloStudy.slot_mean(dem[D]["profile"], D, "vz")
        phiE = siloStudy.slot_mean(r["profile"], D, "phi")
        vzE = siloStudy.slot_mean(r["profile"], D, "vz") / velocity
        lines.append(f"| {D:g} | {LABELS[variant]} | {r['W']:.4g} | {100 * (r['W'] / r['demW'] - 1):+.1f} % | "
                     f"{phiE:.3f} ({phiD:.3f}) | {-vzE:.2f} ({-vzD:.2f}) | {r['cpu']:.0f} |")
    path = os.path.join(here, "results.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()
