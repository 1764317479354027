#!/usr/bin/python3
"""results.md and deposit.png of validation/nonLocal/deposit from dem/*.json (dem.py) and the
OpenFOAM cases' summary.json (continuum.py); called by ./run."""

import argparse
import csv
import functools
import glob
import json
import os
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.join(root, "validation", "demToContinuum"))
from common import platform_line, read_coefficients  # noqa: E402

D = 1e-3
COEFFS = os.path.join(root, "validation", "demToContinuum", "chute", "fit", "granularRheologyCoeffs")
BRACKETS = os.path.join(root, "validation", "nonLocal", "dem", "hstop.csv")


@functools.lru_cache(maxsize=None)  # the table and the plot ask for the same ones (a bisection each)
def model_hstop(angle, amplitude, ratio, resting=0.0, IA=1.0, stress=0.0):
    """The model's h_stop through layerFlowProfile stopping (g = 0 base), in d: the core's closed form, or with
    the flow-dependent amplitude (resting > 0) the saddle-node of the 1-D layer's flowing branch."""
    c = read_coefficients(COEFFS)
    sets = ",".join(f"{k},{c[k]:.10g}" for k in ("phiC", "etaS", "alphaQS", "alphaInert", "alphaInt", "I0",
                                                  "alpha1", "beta1"))
    out = subprocess.run([os.path.join(root, "platforms", "bin", "layerFlowProfile"), "--k", "2568", "--set", sets,
                          "--normal-stress-ratio", str(ratio), "--points", "1001", "stopping",
                          "--amplitude", str(amplitude), "--resting-amplitude", str(resting),
                          "--amplitude-inertial-number", str(IA), "--amplitude-stress", str(stress), "--angle", str(angle)],
                         capture_output=True, text=True, check=True).stdout
    rows = [line for line in out.splitlines() if line and line[0].isdigit()]
    return float(rows[0].split(",")[1]) / D


def dem_bracket(angle):
    """The lowered-layer h_stop bracket (mass heights) at this angle, or None."""
    rows = [r for r in csv.DictReader(open(BRACKETS)) if abs(float(r["angle"]) - angle) < 1e-9]
    stops = [float(r["mass_height"]) for r in rows if r["verdict"] == "stops"]
    flows = [float(r["mass_height"]) for r in rows if r["verdict"] == "flows"]
    if not stops or not flows:
        return None
    return max(stops), min(flows)


def run_label(s):
    """An OpenFOAM run's model, as the table and the plot name it."""
    label = "local" if s["amplitude"] is None else f"nonLocal A = {s['amplitude']:g}"
    if s.get("resting_amplitude") and s.get("amplitude_stress"):
        label += f", A_rest = {s['resting_amplitude']:g}, sigma_A = {s['amplitude_stress']:g} Pa"
    elif s.get("resting_amplitude"):
        label += f", A_rest = {s['resting_amplitude']:g}, I_A = {s['amplitude_inertial_number']:g}"
    if s.get("material_fraction"):
        label += f", materialFraction {s['material_fraction']:g}"
    return label


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--dem", default=os.path.join(here, "dem"))
    parser.add_argument("--output", default=os.path.join(here, "output"))
    parser.add_argument("--ratio", type=float, default=1.051)
    args = parser.parse_args()

    dem = {}
    for path in sorted(glob.glob(os.path.join(args.dem, "a*-H*-L*.json"))):
        s = json.load(open(path))
        dem[float(os.path.basename(path)[1:].split("-")[0])] = s
    runs = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(args.output, "*", "summary.json")))]

    lines = ["# The deposit of a finite mass on a rough slope: DEM against the continuum", "",
             f"Written by `validation/nonLocal/deposit/run` on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; "
             f"{platform_line()}.", "",
             "## Protocol", "",
             "- **DEM** (`dem.py`): a layer poured and settled at theta = 0 in a 10 x 10 d box (the chain's contact law: "
             "Hooke, mu = 0.5, e = 0.88313, k_t = 2/7 k_n, K = 2e5; packing base of seed 1) is tiled into a block of "
             "length L0 at rest on a base tiled over a periodic box (long enough that the mass never meets its own "
             "tail) and released at theta. At rest: kinetic energy per mobile sphere below 1e-5 m g d for "
             "10 sqrt(d/g). Deposit thickness: the mass height h(x) (sphere volume per 2 d bin over bin x width x "
             "phi of the deposit's interior), averaged over the middle third of the deposit's extent (h > 0.5 d); "
             "also the largest 10 d running mean.",
             "- **Continuum** (`continuum.py`, `tests/openfoam/cases/slopeDeposit`): interFoam, 2-D, cells of 1 d, "
             "predictor off; the chain's fitted constants "
             "(`validation/demToContinuum/chute/fit/granularRheologyCoeffs`), eta against sigma_yy with "
             f"r = {args.ratio} (the chain's mean), d = 1 mm, rhoS = 2500 kg/m3, k = K m g/d, rho = rhoS phi of the "
             "DEM block; the block of the DEM's mass height rounded to whole cells and its length; rough floor "
             "(no slip; fluidity fixedValue 0), air above. Its thickness: sum of alpha dy per column, the same two "
             "measures. The non-local model's own h_stop: the core's closed form (pi/2) A d/sqrt(r tan theta - "
             "mu_s) (`layerFlowProfile stopping`); with the flow-dependent amplitude (A_rest, I_A) the saddle-node of "
             "the 1-D layer's flowing branch (the same tool, 1001 nodes, rho = 1500 kg/m3).", ""]

    lines += ["## DEM", "",
              "| theta | spheres (mobile) | block [d] | at rest from [sqrt(d/g)] | spheres faster than 0.01 sqrt(g d): "
              "all, in the deposit | fastest in the deposit [sqrt(g d)] | extent [d] | thickness, middle third [d] "
              "| largest 10 d mean [d] | phi | lowered-layer h_stop bracket [d] | CPU [s] |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for angle, s in sorted(dem.items()):
        dep, r, prot = s["deposit"], s["results"], s["protocol"]
        bracket = dem_bracket(angle)
        rest = f"{r['at_rest_from']:.0f}" if r.get("at_rest") else f"not by {r['ended_at']:.0f}"
        motion = s.get("motion", {})
        moving = (f"{motion['spheres_faster_than_0.01']}, {motion['of_them_in_the_deposit']} | "
                  f"{motion['max_speed_in_the_deposit']:.3g}") if motion else "- | -"
        lines.append(f"| {angle:g} | {dep['mobile']} | {prot['block_length']:g} x {prot['block_height']:g} (nominal) | "
                     f"{rest} | {moving} | {dep['extent']:.0f} | {dep['thickness_middle_third']:.2f} | "
                     f"{dep['thickness_running_10d']:.2f} | {dep['phi_interior']:.3f} | "
                     f"{'%.2f-%.2f' % bracket if bracket else '-'} | {s['cpu_s']:.0f} |")
    lines += ["", "## Continuum against the DEM", "",
              "| theta | model | end [s] | at rest (max \\|U\\| < 1e-3 m/s) | max \\|U\\| [m/s] | kinetic energy / peak | "
              "extent [d] | thickness, middle third [d] | against the DEM deposit | largest 10 d mean [d] | "
              "model h_stop [d] | thickness / model h_stop | CPU [s] |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in sorted(runs, key=lambda s: (s["angle"], s["amplitude"] or 0, s.get("resting_amplitude") or 0,
                                         s.get("amplitude_stress") or 0, s.get("material_fraction") or 0)):
        angle = s["angle"]
        label = run_label(s)
        thick = s["thickness_middle_third"] / D
        ref = dem.get(angle)
        against = f"{100 * (thick / ref['deposit']['thickness_middle_third'] - 1):+.1f} %" if ref else "-"
        hs = model_hstop(angle, s["amplitude"], args.ratio, s.get("resting_amplitude", 0.0),
                         s.get("amplitude_inertial_number", 1.0), s.get("amplitude_stress", 0.0)) if s["amplitude"] else None
        if s.get("at_wall"):
            lines.append(f"| {angle:g} | {label} | {s['time']:g} | no: the grains reach an end wall |"
                         f" {s['u_max']:.2e} | {s['ke_end_over_peak']:.1e} | - | - | - | - | - | - | "
                         f"{s['cpu_s']:.0f} |")
            continue
        lines.append(f"| {angle:g} | {label} | {s['time']:g} | {'yes' if s['u_max'] < 1e-3 else 'no'} | "
                     f"{s['u_max']:.2e} | {s['ke_end_over_peak']:.1e} | {s['extent'] / D:.0f} | {thick:.2f} | "
                     f"{against} | {s['thickness_running_10d'] / D:.2f} | {'%.2f' % hs if hs else '-'} | "
                     f"{'%.3f' % (thick / hs) if hs else '-'} | {s['cpu_s']:.0f} |")
    lines.append("")
    open(os.path.join(here, "results.md.tmp"), "w").write("\n".join(lines) + "\n")
    os.replace(os.path.join(here, "results.md.tmp"), os.path.join(here, "results.md"))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    angles = sorted(set(list(dem) + [s["angle"] for s in runs]))
    fig, axes = plt.subplots(len(angles), 1, figsize=(9, 3.2 * len(angles)), squeeze=False)
    for ax, angle in zip(axes[:, 0], angles):
        if angle in dem:
            dep = dem[angle]["deposit"]
            ax.step(dep["x"], dep["h"], where="mid", color="k", label="DEM deposit")
        for s in runs:
            if s["angle"] != angle:
                continue
            xs = [x / D for x in s["x"]]
            hs = [h / D for h in s["h"]]
            x0 = s["tail"] / D  # the deposit's tail (checkDeposit's measure)
            label = run_label(s)
            ax.plot([x - x0 for x in xs], hs, label=f"OpenFOAM {label}, t = {s['time']:g} s")
            if s["amplitude"]:
                ax.axhline(model_hstop(angle, s["amplitude"], args.ratio, s.get("resting_amplitude", 0.0),
                                              s.get("amplitude_inertial_number", 1.0), s.get("amplitude_stress", 0.0)),
                           ls=":", lw=0.8,
                           label=f"model h_stop ({run_label(s)[9:]})")
        bracket = dem_bracket(angle)
        if bracket:
            ax.axhspan(*bracket, color="C3", alpha=0.2, label="DEM h_stop bracket (lowered layers)")
        ax.set_xlim(left=-5)
        ax.set_ylim(bottom=0)
        ax.set_xlabel("x / d from the deposit's tail")
        ax.set_ylabel("thickness / d")
        ax.set_title(f"theta = {angle:g} deg")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(here, "deposit.png"), dpi=110)


if __name__ == "__main__":
    main()
