#!/usr/bin/python3
"""The Euler-Euler chute (tutorials/twoPhaseEulerFoam/chute) at the chain's h = 20 d DEM chutes
(validation/demToContinuum/chute/dem), against them and against the incompressible model at the
same parameters; called by ./run.

Per DEM state (angle): the case gets the angle, the DEM's mass height (mobile volume / (area bulk
phi)) as its layer height with cells of about 0.5 d, the DEM's bulk phi as the first guess of
its initial solid fraction (setSteadyLayer then sets the law's: the layer's mass differs from the DEM's
by the difference of the two, ~0.3 %), the chute chain's fitted constants, the normal-stress
ratio r = sigma_zz/p of the chain's simple shear at the state (--ratio chain, as the chain's
incompressible rows; --ratio tutorial: the tutorial's one value) and the tutorial's start (the
local law's steady layer at the case's angle and height, setSteadyLayer). It runs in segments of --segment seconds until the grains'
velocity changes by less than --max-change between the last two writes (--write-interval apart;
the tutorial's checkProfile --max-change), at most to --max-time. The incompressible model:
layerFlowProfile chute at the same height, bulk density rhoS phi_DEM, constants and
normalStressRatio, and the chain's own rows (validation/demToContinuum/chute/results.md).

Every case writes summary.json when done and is skipped when it exists; an unfinished case
continues from its latest write.
"""

import argparse
import json
import os
import re
import shutil
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.dirname(here))
sys.path.insert(0, os.path.join(os.path.dirname(here), "chute"))
sys.path.insert(0, os.path.join(root, "tutorials", "tools"))
from common import (Progress, binding_line, cpu_until, openfoam_environment, platform_line,  # noqa: E402
                    read_coefficients, run, set_entries, time_step_record, write_json)
import chain  # noqa: E402  (units, layer_flow)
import report  # noqa: E402  (metrics, interpolate)
import foamCase  # noqa: E402

TUTORIAL = os.path.join(root, "tutorials", "twoPhaseEulerFoam", "chute")
CHAIN = os.path.join(os.path.dirname(here), "chute")
UNITS = dict(D=chain.D, RHO_S=chain.RHO_S, G=chain.G, VELOCITY_UNIT=chain.VELOCITY_UNIT)
# The chain's DEM chutes at h = 20 d (committed runs): angle -> file stem
STATES = {23: "h20a23t300", 24: "h20a24t400", 25: "h20a25t400"}


def dem_state(angle):
    """The DEM chute as the chain reads it: summary, profiles, bulk bins, base offset, bulk phi."""
    base = os.path.join(CHAIN, "dem", STATES[angle])
    c = chain.read_chute(base)
    return dict(name=STATES[angle], **c, phiBulk=statistics.median(row["phi"] for row in c["bulk"]),
                cpu=float(open(base + ".time").read().split()[0]), source=os.path.relpath(base, root))


def check_write(case, t, env):
    """checkProfile of the tutorial at the write t: surface velocity [m/s], bulk phi, change since
    the write before."""
    log = os.path.join(case, "log.checkProfile")
    run(["./checkProfile", "--time", t, "--tolerance", 100, "--phi-tolerance", 100, "--max-change", 100], log,
        cwd=case, env=env)
    line = open(log).read()
    return dict(t=t, surface=float(re.search(r"surface velocity ([-0-9.e+]+) m/s", line).group(1)),
                phi=float(re.search(r"bulk phi ([-0-9.e+]+)", line).group(1)),
                change=float(re.search(r"change since t = \S+ s ([-0-9.e+]+) %", line).group(1)) / 100)


def euler_chute(work, angle, dem, args, env, progress=None, ratio=None):
    """The tutorial's chute at this DEM state and normalStressRatio ratio (None: the tutorial's), run
    until steady; returns its summary."""
    case = os.path.join(work, f"a{angle:g}" + ("" if ratio is None else f"-r{ratio:.4g}"))
    done = os.path.join(case, "summary.json")
    if os.path.exists(done):
        return dict(json.load(open(done)), resumed=True)
    H = dem["summary"]["results"]["height"]  # d
    nCells = round(H / args.cell)
    dy = H / nCells
    nAir = round(args.air / dy)
    state = os.path.join(case, "segments.json")
    if not os.path.exists(state):
        if os.path.exists(case):
            shutil.rmtree(case)
        shutil.copytree(TUTORIAL, case)
        shutil.copy(os.path.join(CHAIN, "fit", "granularRheologyCoeffs"), os.path.join(case, "constant"))
        D = chain.D
        set_entries(os.path.join(case, "constant", "caseParameters"), dict(
            angle=f"{angle:g}", height=f"{H * D:.10g}", nCells=nCells, airHeight=f"{nAir * dy * D:.10g}",
            nAirCells=nAir, alpha0=f"{dem['phiBulk']:.10g}",
            demSurfaceVelocity=f"{dem['summary']['results']['surface_velocity'] * chain.VELOCITY_UNIT:.10g}",
            demPhi=f"{dem['phiBulk']:.10g}", **({} if ratio is None else dict(normalStressRatio=f"{ratio:.10g}"))))
        set_entries(os.path.join(case, "system", "controlDict"), dict(
            endTime=f"{args.segment:g}", writeInterval=f"{args.write_interval:g}"))
        cpu = 0.0
        shutil.rmtree(os.path.join(case, "0"), ignore_errors=True)
        shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
        for app in (["blockMesh"], ["./setSteadyLayer"]):  # the tutorial's start: the local law's steady layer
            cpu += run(app, os.path.join(case, "log." + os.path.basename(app[0])), cwd=case, env=env)
        write_json(state, dict(segments=[], cpuSetUp=cpu, history=[]))
    record = json.load(open(state))
    while True:
        times = foamCase.time_directories(case)
        tEnd = times[-1][0]
        history = record["history"]
        if history and (history[-1]["change"] <= args.max_change or tEnd >= args.max_time - 1e-9):
            break
        end = min(tEnd + args.segment, args.max_time)
        if progress:
            print(f"    angle {angle:g}: t = {tEnd:g} s -> {end:g} s" +
                  (f" (last change {100 * history[-1]['change']:.2f} %, u_s {history[-1]['surface']:.4g} m/s)"
                   if history else ""), file=sys.stderr, flush=True)
        set_entries(os.path.join(case, "system", "controlDict"), dict(
            startFrom="latestTime", endTime=f"{end:g}"))
        segment = len(record["segments"])
        log = os.path.join(case, f"log.twoPhaseEulerFoam.{segment}")
        cpu = run(["twoPhaseEulerFoam"], log, cwd=case, env=env)
        cpu += run(["postProcess", "-func", "writeCellCentres"], os.path.join(case, "log.postProcess"), cwd=case,
                   env=env)
        known = {round(h["t"], 9) for h in history}
        for t, _ in foamCase.time_directories(case):
            if t > 0 and round(t, 9) not in known:  # the writes of this segment (or of an interrupted one)
                history.append(check_write(case, t, env))
        record["segments"].append(dict(start=tEnd, end=end, cpu=cpu, timeStep=time_step_record(log)))
        write_json(state, record)
    last = record["history"][-1]
    steadyFrom = first_steady(record["history"], args.max_change)
    summary = finish(case, angle, dem, record, args)
    logs = [os.path.join(case, f"log.twoPhaseEulerFoam.{i}") for i in range(len(record["segments"]))]
    summary.update(steady=last["change"] <= args.max_change, steadyFrom=steadyFrom,
                   cpuToSteady=None if steadyFrom is None else record["cpuSetUp"] + cpu_until(logs, steadyFrom))
    write_json(done, summary)
    return summary


def first_steady(history, maxChange):
    """The first write from which every later change stays within maxChange."""
    t = None
    for h in reversed(history):
        if h["change"] > maxChange:
            break
        t = h["t"]
    return t


def finish(case, angle, dem, record, args):
    """Profiles of the last write against the DEM's: u(z) (metrics of the chain), phi(z) in the bulk bins."""
    t, latest = foamCase.time_directories(case)[-1]
    y = [c[1] for c in foamCase.read_internal_field(os.path.join(latest, "C"))]
    n = len(y)
    alpha = foamCase.read_internal_field(os.path.join(latest, "alpha.particles"), n)
    u = [v[0] for v in foamCase.read_internal_field(os.path.join(latest, "U.particles"), n)]
    last = record["history"][-1]
    entry = dict(z=y, u=u, surface=last["surface"])
    m = report.metrics(dem, entry, UNITS)
    D = chain.D
    phiDiff = [report.interpolate(y, alpha, (row["z"] - dem["z0"]) * D) - row["phi"] for row in dem["bulk"]]
    cpu = record["cpuSetUp"] + sum(s["cpu"] for s in record["segments"])
    steps = sum(s["timeStep"]["steps"] for s in record["segments"])
    simulated = sum(s["end"] - s["start"] for s in record["segments"])
    binding = {}
    for s in record["segments"]:
        for k, v in s["timeStep"]["binding"].items():
            binding[k] = binding.get(k, 0) + v * s["timeStep"]["steps"]
    return dict(angle=angle, t=t, surface=last["surface"], surfaceError=m["surfaceError"], L2=m["L2"], Linf=m["Linf"],
                phiBulk=last["phi"], phiBulkError=last["phi"] - dem["phiBulk"],
                phiMaxError=max(phiDiff, key=abs), phiMeanError=sum(phiDiff) / len(phiDiff), change=last["change"],
                cpu=cpu, steps=steps, simulated=simulated, meanDeltaT=simulated / steps,
                binding={k: v / steps for k, v in binding.items()}, history=record["history"],
                z=y, alpha=alpha, u=u)


def incompressible(dem, angle, ratio, bin_dir):
    """layerFlowProfile chute at the Euler-Euler case's height, rho = rhoS phi_DEM, our fit, ratio."""
    fitted = read_coefficients(os.path.join(CHAIN, "fit", "granularRheologyCoeffs"))
    H = dem["summary"]["results"]["height"] * chain.D
    rows, _, cpu = chain.layer_flow(bin_dir, fitted, "--rho", chain.RHO_S * dem["phiBulk"], "--gravity", chain.G,
                                    "--height", H, "--points", 4001, "--normal-stress-ratio", ratio, "chute",
                                    "--angle", angle)
    entry = dict(z=[r["z"] for r in rows], u=[r["u"] for r in rows], surface=rows[-1]["u"], cpu=cpu)
    m = report.metrics(dem, entry, UNITS)
    return dict(surface=rows[-1]["u"], surfaceError=m["surfaceError"], L2=m["L2"], Linf=m["Linf"], cpu=cpu,
                z=entry["z"], u=entry["u"])


def chain_rows():
    """The chain's incompressible rows (eta vs sigma_zz, our fit) at h = 20 d from its results.md."""
    rows = {}
    for line in open(os.path.join(CHAIN, "results.md")):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 10 and cells[0] == "20" and cells[2] == "our fit, eta vs sigma_zz":
            rows[(int(cells[1]), cells[3].split(" (")[0])] = dict(surface=float(cells[4]), error=cells[5],
                                                                   cpu=float(cells[9]))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--angles", type=int, nargs="+", default=sorted(STATES), choices=sorted(STATES))
    parser.add_argument("--output", default=os.path.join(here, "output"), help="OpenFOAM cases (resumable)")
    parser.add_argument("--report-dir", default=here)
    parser.add_argument("--bin", default=os.path.join(root, "platforms", "bin"))
    parser.add_argument("--cell", type=float, default=0.5, help="cell size across the layer [d]")
    parser.add_argument("--air", type=float, default=10.0, help="air above the layer [d]")
    parser.add_argument("--segment", type=float, default=2.0, help="run length between steadiness checks [s]")
    parser.add_argument("--write-interval", type=float, default=0.5, help="[s]; steadiness is measured between writes")
    parser.add_argument("--max-change", type=float, default=0.01, help="steady: velocity change between the last "
                        "two writes, over its largest value")
    parser.add_argument("--max-time", type=float, default=30.0, help="stop here even if not steady [s]")
    parser.add_argument("--ratio", choices=("chain", "tutorial"), default="chain",
                        help="normalStressRatio: the chain's simple-shear sigma_zz/p at each state (as its "
                        "incompressible rows) or the tutorial's one value for all")
    args = parser.parse_args()
    for name, value, lo in (("--cell", args.cell, 0), ("--segment", args.segment, 0),
                            ("--write-interval", args.write_interval, 0), ("--max-change", args.max_change, 0)):
        if not value > lo:
            sys.exit(f"chute: {name} {value:g}: must be > {lo:g}")
    if args.max_time < args.segment:
        sys.exit(f"chute: --max-time {args.max_time:g} s: must be at least --segment {args.segment:g} s")
    env = openfoam_environment(root)
    tutorialRatio = foamCase.read_parameters(os.path.join(TUTORIAL, "constant", "caseParameters"))["normalStressRatio"]
    chainRatios = chain_ratios()
    missing = [a for a in args.angles if a not in chainRatios]
    if args.ratio == "chain" and missing:
        sys.exit(f"chute: no simple-shear sigma_zz/p for {missing} deg in {CHAIN}/results.md (run the chain first)")
    ratios = {a: tutorialRatio if args.ratio == "tutorial" else chainRatios[a] for a in args.angles}
    progress = Progress([(f"Euler-Euler chute {a} deg", 600) for a in args.angles])
    results = {}
    for a in args.angles:
        progress.begin(f"Euler-Euler chute h = 20 d, {a} deg")
        dem = dem_state(a)
        ratio = None if args.ratio == "tutorial" else ratios[a]
        ee = euler_chute(args.output, a, dem, args, env, progress, ratio)
        results[a] = dict(dem=dem, ee=ee, incompressible=incompressible(dem, a, ratios[a], args.bin))
        progress.end(skipped=ee.get("resumed", False))
    write_report(args, results, ratios)


def chain_ratios():
    """sigma_zz/p of the chain's simple shear at each h = 20 d chute's bulk state (its results.md,
    'Normal stresses'): angle -> r, the ratio the chain's incompressible rows use."""
    ratios = {}
    section = False
    for line in open(os.path.join(CHAIN, "results.md")):
        section = section or line.startswith("## Normal stresses")
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if section and len(cells) == 10 and cells[0] == "20":
            ratios[int(cells[1])] = float(cells[5])
    return ratios


def write_report(args, results, ratios):
    V = chain.VELOCITY_UNIT
    chainRows = chain_rows()
    lines = ["# The Euler-Euler chute against the DEM", "",
             f"Written by `validation/demToContinuum/chuteEulerEuler/run` on {platform_line()}; OpenFOAM one process "
             "at nice 10, one at a time.", "",
             "DEM: the chain's h = 20 d chutes (`validation/demToContinuum/chute/dem`; Silbert contact K = 2e5, "
             "e = 0.883, mu = 0.5, rough base). Euler-Euler: `tutorials/twoPhaseEulerFoam/chute` with the DEM's mass "
             f"height as its layer height (cells of about {args.cell:g} d, {args.air:g} d of air above), the DEM's "
             "bulk phi as the first guess of its initial solid fraction (setSteadyLayer sets the law's), the chain's "
             "fitted constants, "
             "normalStressRatio r = " + ", ".join(f"{ratios[a]:g} at {a}" for a in sorted(results)) + " deg ("
             + ("the tutorial's" if args.ratio == "tutorial" else "the chain's simple-shear sigma_zz/p at each state, "
                "as its incompressible rows") + "), started as the tutorial in the local law's steady layer "
             "(setSteadyLayer), run until the grains' velocity changes by less than "
             f"{100 * args.max_change:g} % between writes {args.write_interval:g} s apart (at most {args.max_time:g} s). "
             "Incompressible: layerFlowProfile chute (the same law, eta against p/r) at the same height, rho = rhoS "
             "phi_DEM, the same constants and r; and the chain's own rows (eta vs sigma_zz, our fit, r "
             "per state from simple shear at its bulk state). Surface velocity in sqrt(g d) "
             f"(= {V:.4g} m/s); phi and u in the DEM's bulk bins (2 d above the base to 2 d below the surface), the "
             "continuum's base at the DEM's surface minus the mass height; L2: r.m.s. |u - u_DEM| over those bins "
             "over the DEM's surface velocity.", "",
             "Goals: phi(z) within 0.01 of the DEM's (every bulk bin) and the surface velocity within 5 %.", "",
             "| theta | DEM u_s | DEM phi | Euler-Euler u_s | error | L2 | bulk phi | error | largest phi(z) error "
             "| goals | steady from t [s] | simulated [s] | CPU s | steps | step set by |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---|"]
    verdicts = []
    for a, r in sorted(results.items()):
        dem, ee = r["dem"], r["ee"]
        us = dem["summary"]["results"]["surface_velocity"]
        okU, okPhi = abs(ee["surfaceError"]) <= 0.05, abs(ee["phiMaxError"]) <= 0.01
        verdicts.append((okU, okPhi))
        binding = binding_line(ee)
        steady = f"{ee['steadyFrom']:g}" if ee["steady"] else f"not steady (change {100 * ee['change']:.2f} %)"
        lines.append(f"| {a} | {us:.2f} | {dem['phiBulk']:.4f} | {ee['surface'] / V:.2f} | "
                     f"{100 * ee['surfaceError']:+.1f} % | {100 * ee['L2']:.1f} % | {ee['phiBulk']:.4f} | "
                     f"{ee['phiBulkError']:+.4f} | {ee['phiMaxError']:+.4f} | u_s {'met' if okU else 'NOT met'}, "
                     f"phi {'met' if okPhi else 'NOT met'} | {steady} | {ee['simulated']:g} | {ee['cpu']:.0f} | "
                     f"{ee['steps']} | {binding} |")
    lines += ["", f"Surface velocity within 5 %: met at {sum(v[0] for v in verdicts)} of {len(verdicts)} angles; "
              f"phi(z) within 0.01: met at {sum(v[1] for v in verdicts)} of {len(verdicts)}.", "",
              "## The incompressible model at the same states", "",
              "| theta | r | DEM u_s | Euler-Euler u_s | layerFlow u_s (this height, this r) | error | L2 | chain: layerFlow "
              "u_s (r per state) | error | chain: interFoam u_s | error | CPU s (Euler-Euler, layerFlow) |",
              "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for a, r in sorted(results.items()):
        dem, ee, inc = r["dem"], r["ee"], r["incompressible"]
        us = dem["summary"]["results"]["surface_velocity"]
        lf, of = chainRows.get((a, "layerFlow")), chainRows.get((a, "OpenFOAM"))
        lines.append(f"| {a} | {ratios[a]:g} | {us:.2f} | {ee['surface'] / V:.2f} | {inc['surface'] / V:.2f} | "
                     f"{100 * inc['surfaceError']:+.1f} % | {100 * inc['L2']:.1f} % | "
                     f"{lf['surface'] if lf else '—'} | {lf['error'] if lf else '—'} | "
                     f"{of['surface'] if of else '—'} | {of['error'] if of else '—'} | {ee['cpu']:.0f}, {inc['cpu']:.2f} |")
    lines += ["", "## How the Euler-Euler chute approaches its steady state", "",
              "Surface velocity [sqrt(g d)] and bulk phi at each write; the change is the largest change of the "
              "grains' velocity since the write before, over its largest value.", "",
              "| theta | " + " | ".join(["t [s]: u_s / phi / change"]) + " |", "|---:|---|"]
    for a, r in sorted(results.items()):
        h = r["ee"]["history"]
        lines.append(f"| {a} | " + "; ".join(f"{x['t']:g}: {x['surface'] / V:.2f} / {x['phi']:.4f} / "
                                            f"{100 * x['change']:.1f} %" for x in h) + " |")
    with open(os.path.join(args.report_dir, "results.md.tmp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(os.path.join(args.report_dir, "results.md.tmp"), os.path.join(args.report_dir, "results.md"))
    print("\n".join(lines))
    plots(args, results)


def plots(args, results):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("chute: matplotlib missing, no plots", file=sys.stderr)
        return
    V, D = chain.VELOCITY_UNIT, chain.D
    fig, axes = plt.subplots(2, len(results), figsize=(3.6 * len(results), 7), sharey=True, squeeze=False)
    for j, (a, r) in enumerate(sorted(results.items())):
        dem, ee, inc = r["dem"], r["ee"], r["incompressible"]
        z = [row["z"] - dem["z0"] for row in dem["profiles"]]
        axes[0][j].plot([row["u"] for row in dem["profiles"]], z, "k.", label="DEM")
        axes[0][j].plot([u / V for u in ee["u"]], [y / D for y in ee["z"]], "-", label="Euler-Euler")
        axes[0][j].plot([u / V for u in inc["u"]], [y / D for y in inc["z"]], "--", label="layerFlow (incompressible)")
        axes[1][j].plot([row["phi"] for row in dem["profiles"]], z, "k.", label="DEM")
        axes[1][j].plot(ee["alpha"], [y / D for y in ee["z"]], "-", label="Euler-Euler")
        axes[1][j].set_xlim(0.5, 0.62)
        axes[0][j].set_title(f"h = 20 d, {a} deg", fontsize=9)
        axes[0][j].set_xlabel("u [$\\sqrt{g d}$]")
        axes[1][j].set_xlabel("$\\phi$")
    for row in axes:
        row[0].set_ylabel("z above the continuum base [d]")
        row[0].set_ylim(-1, 25)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.report_dir, "profiles.png"), dpi=120)


if __name__ == "__main__":
    main()
