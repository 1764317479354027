#!/usr/bin/python3
"""The fill height in the silo comparison; called by ./run.

The DEM silo keeps its fill at 50 d by re-insertion; the continuum cannot refill and starts at
three widths (150 d), draining to 111-145 d over its window. Does W depend on the fill there?
  DEM: validation/demSilo at fill 100 d (runs-fill100: every orifice) and 150 d (runs-fill150:
       D = 12 d) beside the series' 50 d (runs; `validation/demSilo/run --fill H`);
  continuum: tutorials/twoPhaseEulerFoam/silo on cells of 1 d (as ../results.md) filled three
       widths high at every orifice and 1.5 widths at D = 12 and 16 d; W over bins of 0.05 s
       after the start against the fill's mass height then.
Writes results.md and fill.png here; cases in ../output (shared with ../run) and ../output/fill1.5.
Fill heights are mass heights at phi 0.6, the DEM's definition (N = 0.6 W L_y H/(pi/6)).
"""

import argparse
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
silo = os.path.dirname(here)
root = os.path.abspath(os.path.join(here, "..", "..", "..", ".."))
sys.path.insert(0, silo)
sys.path.insert(0, os.path.dirname(silo))
import silo as siloStudy  # noqa: E402
from common import Progress, openfoam_environment, platform_line  # noqa: E402

DEM_FOLDERS = {50: "runs", 100: "runs-fill100", 150: "runs-fill150"}
HALF_FILL_ORIFICES = (12.0, 16.0)
BIN = 0.05  # s
NOMINAL_PHI = 0.6
START = 0.1  # s: the tutorial's startUpTime; bins before it are the start


def dem_fills():
    """{fill: {D: summary}} of the DEM silos at each fill."""
    fills = {}
    for fill, folder in DEM_FOLDERS.items():
        runs = siloStudy.dem_runs(os.path.join(root, "validation", "demSilo", folder))
        if runs:
            fills[fill] = runs
    return fills


def mass_height_series(summary, fillRatio):
    """(t, W [kg/(m s)], fill mass height [d] at the bin's middle) per bin of BIN seconds after the start."""
    width = summary["width"] * siloStudy.D_SI
    fill0 = fillRatio * width * siloStudy.tutorial_parameter("alpha0") / NOMINAL_PHI
    massUnit = siloStudy.RHO_S * NOMINAL_PHI * width  # kg/m per m of mass height
    drained, bins = 0.0, {}
    series = summary["series"]  # 1 ms bins
    step = series[1][0] - series[0][0]
    for t, W in series:
        acc = bins.setdefault(int(t / BIN + 1e-9), [0.0, 0, drained, drained])  # sum W, samples, drained at start, end
        drained += W * step
        acc[0] += W
        acc[1] += 1
        acc[3] = drained
    rows = []
    for b, (sumW, n, before, after) in sorted(bins.items()):
        if (b + 1) * BIN <= START + 1e-9 or n < 0.9 * BIN / step:
            continue
        height = fill0 - 0.5 * (before + after) / massUnit
        rows.append(((b + 0.5) * BIN, sumW / n, height / siloStudy.D_SI))
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cases", default=os.path.join(silo, "output"), help="OpenFOAM cases (resumable)")
    args = p.parse_args()
    dem = dem_fills()
    if 50 not in dem:
        sys.exit("fill: no DEM silos in validation/demSilo/runs; run validation/demSilo/run first")
    env = openfoam_environment(root)
    orifices = sorted(dem[50])
    jobs = [(D, 1.5) for D in HALF_FILL_ORIFICES if D in dem[50]] + [(D, 3.0) for D in orifices]
    steps = [(f"Euler-Euler D = {D:g} d, fill {r:g} widths", 400 if r > 2 else 300) for D, r in jobs]
    progress = Progress(steps)
    runs = {}
    for (D, ratio), (name, _) in zip(jobs, steps):
        progress.begin(name)
        caseArgs = argparse.Namespace(dx=1.0, window=(0.15, 0.35), fill_ratio=ratio, fall=20.0)
        folder = args.cases if ratio == 3.0 else os.path.join(args.cases, f"fill{ratio:g}")
        runs[(D, ratio)] = siloStudy.euler_silo(folder, D, float(dem[50][D]["input"]["width"]), dem_W(dem[50][D])[0],
                                                caseArgs, env)
        progress.end()
    write_report(dem, runs, orifices)


def dem_W(run):
    return run["results"]["W"]["mean"] * siloStudy.RATE_UNIT, run["results"]["W"]["stderr"] * siloStudy.RATE_UNIT


def beverloo_row(label, names, Ds, Ws, errors, rhoBulk):
    """Beverloo's C and k of W [kg/(m s)] at D [d] (errors: the DEM's, or None), rhoBulk in m d^-3."""
    u = siloStudy.RATE_UNIT
    (C, k), (sC, sk) = siloStudy.beverloo_fit(Ds, [W / u for W in Ws], None if errors is None else [e / u for e in errors])
    return f"| {label} | {names} | {C / rhoBulk:.3f} ± {sC / rhoBulk:.3f} | {k:.2f} ± {sk:.2f} |"


def write_report(dem, runs, orifices):
    fills = sorted(dem)
    lines = ["# The fill height in the silo comparison", "",
             f"Written by `validation/demToContinuum/silo/fill/run` on {platform_line()}.", "",
             "DEM: `validation/demSilo` (as `../results.md`) with the fill kept at 50, 100 and 150 d by re-insertion "
             "(`validation/demSilo/run --fill H`); continuum: `tutorials/twoPhaseEulerFoam/silo` on cells of 1 d, "
             "the tutorial's steps, the chute chain's constants (as `../results.md`). Fill heights: mass heights at "
             "phi 0.6 (the DEM's definition of its fill). W in kg/(m s) at d = 1 mm.", "",
             "## DEM: W at each fill", "",
             "| D [d] | " + " | ".join(f"W, fill {f} d | phi_bulk" for f in fills) + " | change of W, 50 to 100 d | "
             "change of W/rho_b |", "|---:|" + "---:|---:|" * len(fills) + "---:|---:|"]
    for D in orifices:
        cells = []
        for f in fills:
            r = dem[f].get(D)
            cells += [f"{dem_W(r)[0]:.3f} ± {dem_W(r)[1]:.3f}", f"{r['results']['phi_bulk']:.4f}"] if r else ["", ""]
        change = ""
        if D in dem.get(100, {}):
            a, b = dem[50][D]["results"], dem[100][D]["results"]
            change = (f"{100 * (b['W']['mean'] / a['W']['mean'] - 1):+.1f} % | "
                      f"{100 * (b['W']['mean'] / b['phi_bulk'] / (a['W']['mean'] / a['phi_bulk']) - 1):+.1f} %")
        lines.append(f"| {D:g} | " + " | ".join(cells) + f" | {change or ' | '} |")
    lines += ["", "## Continuum: W against the fill's height", "",
              "W over bins of 0.05 s after the start (0.1 s) against the fill's mass height at the bin's middle "
              "(the initial fill less what has drained). `fill.png`.", "",
              "| D [d] | filled [widths] | t [s]: W at the mass height [d] |", "|---:|---:|---|"]
    for (D, ratio), r in sorted(runs.items()):
        if "W" not in r:
            lines.append(f"| {D:g} | {ratio:g} | failed |")
            continue
        lines.append(f"| {D:g} | {ratio:g} | " + ", ".join(f"{t:.3f}: {W:.3f} at {h:.0f}"
                                                           for t, W, h in mass_height_series(r, ratio)) + " |")
    lines += ["", "## The comparison at each DEM fill", "",
              "The continuum filled three widths high (W over 0.15-0.35 s, its fill's mass height over that window) "
              "against the DEM at each fill.", "",
              "| D [d] | continuum W | its fill over the window [d] | " +
              " | ".join(f"error against the DEM at fill {f} d" for f in fills) + " |",
              "|---:|---:|---:|" + "---:|" * len(fills)]
    for D in orifices:
        r = runs.get((D, 3.0), {})
        if "W" not in r:
            continue
        heights = [h for t, W, h in mass_height_series(r, 3.0) if 0.15 <= t <= 0.35]
        errs = [f"{100 * (r['W'] / dem_W(dem[f][D])[0] - 1):+.1f} %" if D in dem[f] else "" for f in fills]
        lines.append(f"| {D:g} | {r['W']:.3f} | {max(heights):.0f}-{min(heights):.0f} | " + " | ".join(errs) + " |")
    lines += ["", "Beverloo W = C rho_b sqrt(g) (D - k d)^(3/2) (DEM: weighted by its block errors; rho_b the mean of "
              "phi_bulk over the orifices of the DEM run named; the continuum's C with that rho_b), over every orifice "
              "and over those each other fill has:", "",
              "| fit | orifices | C | k |", "|---|---|---:|---:|"]

    def rho(f, Ds):
        return sum(dem[f][D]["results"]["rho_bulk"] for D in Ds) / len(Ds)  # m d^-3

    def fits(Ds, fillsHere):
        names = ", ".join(f"{D:g}" for D in Ds)
        ee = [D for D in Ds if "W" in runs.get((D, 3.0), {})]
        for f in fillsHere:
            lines.append(beverloo_row(f"DEM, fill {f} d", names, Ds, [dem_W(dem[f][D])[0] for D in Ds],
                                      [dem_W(dem[f][D])[1] for D in Ds], rho(f, Ds)))
        for f in fillsHere:
            if ee == Ds:
                lines.append(beverloo_row(f"continuum (3 widths), rho_b of the DEM at fill {f} d", names, Ds,
                                          [runs[(D, 3.0)]["W"] for D in Ds], None, rho(f, Ds)))

    fits(orifices, [50])
    for f in fills:
        Ds = [D for D in orifices if D in dem[f]]
        if f != 50 and len(Ds) >= 3:
            fits(Ds, [f] if Ds == orifices else [50, f])  # fill 50 over the same orifices, unless listed above
    path = os.path.join(here, "results.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)
    plot(dem, runs)


def plot(dem, runs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    Ds = sorted({D for D, _ in runs if D in HALF_FILL_ORIFICES})
    fig, axes = plt.subplots(1, len(Ds), figsize=(5 * len(Ds), 4), squeeze=False)
    for ax, D in zip(axes[0], Ds):
        for ratio, style in ((3.0, "-o"), (1.5, "-s")):
            r = runs.get((D, ratio), {})
            if "W" in r:
                rows = mass_height_series(r, ratio)
                ax.plot([h for _, _, h in rows], [W for _, W, _ in rows], style, ms=3,
                        label=f"continuum, filled {ratio:g} widths")
        for f in sorted(dem):
            if D in dem[f]:
                W, e = dem_W(dem[f][D])
                ax.errorbar([f], [W], yerr=[e], fmt="k^", ms=6, label="DEM (fill kept)" if f == min(dem) else None)
        ax.set_title(f"D = {D:g} d")
        ax.set_xlabel("fill mass height [d]")
        ax.set_ylabel("W [kg/(m s)]")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(here, "fill.png"), dpi=120)


if __name__ == "__main__":
    main()
