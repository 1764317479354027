#!/usr/bin/python3
"""DEM-to-continuum chain for the chute (issue 12, part 2); called by ./run.

  simple-shear sweep at the chute's contact parameters (granularSweep)
  -> granularFit -> granularRheologyCoeffs
  -> continuum chute (layerFlowProfile chute, OpenFOAM tutorials/chute) with the
     fitted and the paper's constants, at the DEM chutes' h, theta, d, rhoS, k
  -> comparison with the DEM chutes (granularChute profiles) -> results.md + PNGs.

Every step writes its result atomically and is skipped when that result
exists, so a rerun resumes; progress and an ETA go to stderr.

Units: the DEM chute is in Silbert's units (m = d = g = 1, K = k_n d/(m g)).
The continuum runs in SI with d = 1 mm, rhoS = 2500 kg/m3, g = 9.81 m/s2 and
k = K m g / d, so that k d/(m g), hence every dimensionless group, is the DEM's:
  pHat = p d/k = p[m g/d^2]/K,  gammaHat = gammaDot d/sqrt(k/(rhoS d)) = gammaDot[sqrt(g/d)] sqrt(6/(pi K)).
"""

import argparse
import csv
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.dirname(here))
from common import Progress, children_cpu, fresh_case, openfoam_environment, read_coefficients, run, write_json  # noqa: E402

# The chute's contact parameters (granularChute defaults = Silbert et al. 2001).
K = 2e5
RESTITUTION = 0.88313
MU = 0.5
# SI units of the continuum.
D, RHO_S, G = 1e-3, 2500.0, 9.81
MASS = RHO_S * math.pi * D ** 3 / 6
K_SI = K * MASS * G / D                      # N/m
STRESS_UNIT = MASS * G / D ** 2              # Pa per m g/d^2
RATE_UNIT = math.sqrt(G / D)                 # 1/s per sqrt(g/d)
VELOCITY_UNIT = math.sqrt(G * D)             # m/s per sqrt(g d)
GAMMAHAT_PER_RATE = math.sqrt(6 / (math.pi * K))

MODES = {
    "full": dict(
        # gammaHat 3e-4..3e-3 covers the chute's bulk (2e-4..1.3e-3); 1e-4 only around phiC, for the
        # low-rate isochores that fix phiC (and one state below).
        phis="0.55,0.56,0.57,0.58,0.59,0.60", rates="3e-4,1e-3,3e-3",
        extraStates=[(0.55, 1e-4), (0.58, 1e-4), (0.59, 1e-4), (0.60, 1e-4)], particles=1000, strain=4,
        transient=1, fit=["--hard-rate-max", "3e-4", "--fix-softness"],
        # (h, theta, run length): the steady DEM chutes of validation/chuteScan (committed in dem/).
        # plus two run by this chain (h = 10 at 25 deg, h = 20 at 23 deg; written to OUTPUT/dem, copied to dem/)
        # and h = 20 at 21 and 25 deg (run with granularChute into dem/ directly, same options). h = 20 at 22 deg
        # runs 300 as at 21 and 23 (validation/nonLocal/thinLayers/dem.py): the run of 150 still accelerated
        # (its steady window from 110; kept there as a replica, 16 % below the longer run).
        chutes=[(10, 24, 200), (10, 25, 200), (10, 26, 200), (20, 21, 300), (20, 22, 300), (20, 23, 300),
                (20, 24, 400), (20, 25, 400)], chuteArgs=[],
        shearParticles=1000, shearStrain=4, openfoam=True,
        # OpenFOAM with normalStressRatio (eta vs sigma_zz, our fit): where the mapping meets the 5 % goal.
        openfoamSigmaZZ=[(20, 24)]),
    "quick": dict(
        phis="0.56,0.57,0.58,0.59,0.60", rates="1e-3,3e-3", extraStates=[], particles=500, strain=2, transient=0.5,
        fit=["--hard-rate-max", "1e-3", "--fix-hard-shape", "--fix-softness"],
        chutes=[(10, 26, 60)], chuteArgs=["--steady-window", "10"],
        shearParticles=500, shearStrain=2, openfoam=False),
}


def read_profiles(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def read_chute(base):
    """A DEM chute's summary (base.json), depth profiles (base-p.csv), bulk bins (2 d above the highest base
    centre to 2 d below the surface, as validation/lammps/chute) and the continuum's base z0 (the surface minus
    the mass height)."""
    summary = json.load(open(base + ".json"))
    profiles = read_profiles(base + "-p.csv")
    r, md = summary["results"], summary["metadata"]
    lo, hi = md["base_top"] + 2, r["surface_z"] - 2
    return dict(summary=summary, profiles=profiles, bulk=[row for row in profiles if lo <= row["z"] <= hi],
                z0=r["surface_z"] - r["height"])


def layer_flow(binDir, constants, *arguments):
    """Rows of layerFlowProfile (dicts of floats) and its CPU time; constants: None = paper's."""
    command = [os.path.join(binDir, "layerFlowProfile"), "--d", D, "--rhoS", RHO_S, "--k", K_SI, "--mu", MU]
    if constants:
        command += ["--set", ",".join(f"{k},{v:.10g}" for k, v in constants.items())]  # name,value pairs
    command += list(arguments)
    before = children_cpu()
    out = subprocess.run([str(c) for c in command], check=True, capture_output=True, text=True).stdout
    cpu = children_cpu() - before
    comments = [line for line in out.splitlines() if line.startswith("#")]
    rows = list(csv.DictReader(line for line in out.splitlines() if not line.startswith("#")))
    return [{k: float(v) for k, v in r.items()} for r in rows], comments, cpu


def openfoam_chute(work, name, height, theta, gravity, rhoBulk, coeffsFile, endTime, env, normalStressRatio=None):
    """The tutorial's case at these parameters; returns (z [m], u [m/s], surface u, change, CPU s).
    normalStressRatio: the model's entry (None: left out, the default 1, eta against p)."""
    case = os.path.join(work, name)
    done = os.path.join(case, "summary.json")
    summary = fresh_case(case, os.path.join(root, "tutorials", "chute"))
    if summary:
        return summary
    params = os.path.join(case, "constant", "caseParameters")
    text = open(params).read()
    for key, value in dict(d=D, rhoS=RHO_S, k=K_SI, mu=MU, rhoBulk=rhoBulk, angle=theta, height=height,
                           airHeight=height / 4, gravity=gravity, nCells=32, nAirCells=8).items():
        text, n = re.subn(rf"^{key}(\s+)[^;]*;", rf"{key}\g<1>{value:.10g};", text, flags=re.M)
        assert n == 1, key
    open(params, "w").write(text)
    if coeffsFile:
        shutil.copy(coeffsFile, os.path.join(case, "constant", "granularRheologyCoeffs"))
        tp = os.path.join(case, "constant", "transportProperties")
        text = open(tp).read()
        text, n = re.subn(r"^(\s*)mu\s+\$mu;", r'\1#include "granularRheologyCoeffs"', text, flags=re.M)
        assert n == 1
        open(tp, "w").write(text)
    if normalStressRatio is not None:
        tp = os.path.join(case, "constant", "transportProperties")
        text = open(tp).read()
        text, n = re.subn(r"^(\s*)(nuMin\s)", rf"\1normalStressRatio {normalStressRatio:.10g};\n\1\2", text,
                          flags=re.M)
        assert n == 1
        open(tp, "w").write(text)
    # The tutorial's pressure reference point is fixed at z = 12 mm (in its air); put it in this case's air.
    fs = os.path.join(case, "system", "fvSolution")
    text = open(fs).read()
    text, n = re.subn(r"pRefPoint\s+\([^)]*\);", f"pRefPoint       (0.0005 0.0005 {height * 1.2:.10g});", text)
    assert n == 1
    open(fs, "w").write(text)
    cd = os.path.join(case, "system", "controlDict")
    text = open(cd).read()
    text = re.sub(r"^endTime\s+[^;]*;", f"endTime         {endTime:g};", text, flags=re.M)
    text = re.sub(r"^writeInterval\s+[^;]*;", f"writeInterval   {endTime / 8:g};", text, flags=re.M)
    open(cd, "w").write(text)
    cpu = 0.0
    os.makedirs(os.path.join(case, "0"), exist_ok=True)
    for f in os.listdir(os.path.join(case, "0.orig")):
        shutil.copy(os.path.join(case, "0.orig", f), os.path.join(case, "0", f))
    for app in (["blockMesh"], ["setFields"], ["interFoam"], ["postProcess", "-func", "writeCellCentres",
                                                                "-latestTime"]):
        cpu += run(app, os.path.join(case, "log." + app[0]), cwd=case, env=env)
    sys.path.insert(0, os.path.join(root, "tutorials", "tools"))
    import foamCase
    times = foamCase.time_directories(case)
    t, latest = times[-1]
    z = foamCase.read_internal_field(os.path.join(latest, "Cz"))
    n = len(z)
    u = [v[0] for v in foamCase.read_internal_field(os.path.join(latest, "U"), n)]
    uPrev = [v[0] for v in foamCase.read_internal_field(os.path.join(times[-2][1], "U"), n)]
    alpha = foamCase.read_internal_field(os.path.join(latest, "alpha.grains"), n)
    keep = [i for i, a in enumerate(alpha) if a >= 0.5]
    z, u, uPrev = [z[i] for i in keep], [u[i] for i in keep], [uPrev[i] for i in keep]
    uSurface = u[-1] + (u[-1] - u[-2]) * (height - z[-1]) / (z[-1] - z[-2])
    change = max(abs(a - b) for a, b in zip(u, uPrev)) / max(abs(x) for x in u)
    # How it got there: per write the largest change of u since the write before, over its largest value.
    history = []
    for (t0, p0), (t1, p1) in zip(times[1:], times[2:]):
        u0 = [v[0] for v in foamCase.read_internal_field(os.path.join(p0, "U"), n)]
        u1 = [v[0] for v in foamCase.read_internal_field(os.path.join(p1, "U"), n)]
        history.append(dict(t=t1, change=max(abs(a - b) for a, b in zip(u1, u0)) / max(abs(x) for x in u1)))
    summary = dict(z=z, u=u, surface=uSurface, change=change, t=t, tPrev=times[-2][0], cpu=cpu, history=history)
    write_json(done, summary)
    for d in times[1:-1]:  # keep the case small: mesh, 0 and the last time
        shutil.rmtree(d[1])
    return summary


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="reduced chain for ctest (tiny sweep, one short chute, "
                        "layerFlowProfile only)")
    parser.add_argument("--output", help="work and result folder (default: output-full or output-quick here)")
    parser.add_argument("--bin", default=os.path.join(root, "platforms", "bin"))
    parser.add_argument("--no-openfoam", action="store_true")
    parser.add_argument("--fresh", action="store_true", help="delete OUTPUT first (no resume; what ctest does)")
    parser.add_argument("--report-dir", help="where results.md and the PNGs go (default: OUTPUT)")
    parser.add_argument("--tolerance", type=float, default=None,
                        help="quick check: |u_s(fit)/u_s(DEM) - 1| must not exceed this")
    args = parser.parse_args()
    mode = "quick" if args.quick else "full"
    cfg = MODES[mode]
    out = os.path.abspath(args.output or os.path.join(here, "output-" + mode))
    report = os.path.abspath(args.report_dir or out)
    if args.fresh and os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out, exist_ok=True)
    os.makedirs(report, exist_ok=True)
    useOpenFOAM = cfg["openfoam"] and not args.no_openfoam
    b = args.bin
    for tool in ["granularShear", "granularSweep", "granularFit", "granularChute", "layerFlowProfile"]:
        if not os.access(os.path.join(b, tool), os.X_OK):
            sys.exit(f"chain: {b}/{tool} missing; build it first")

    chutes = cfg["chutes"]
    steps = [("simple-shear sweep", 600 if mode == "full" else 40), ("granularFit", 20)]
    steps += [(f"DEM chute h = {h}, theta = {a}", 2.0 * t * h / 10) for h, a, t in chutes]
    steps += [(f"simple shear at the chute's state h = {h}, theta = {a}", 30 if mode == "full" else 5)
              for h, a, t in chutes]
    steps += [(f"continuum h = {h}, theta = {a}", 120 if useOpenFOAM else 2) for h, a, t in chutes]
    progress = Progress(steps)

    # 1. Sweep (granularSweep resumes by itself) and fit.
    progress.begin(steps[0][0])
    sweepCsv = os.path.join(out, "sweep", "results.csv")
    os.makedirs(os.path.dirname(sweepCsv), exist_ok=True)
    states = [(float(p), float(r)) for p in cfg["phis"].split(",") for r in cfg["rates"].split(",")]
    states += cfg["extraStates"]
    statesCsv = os.path.join(out, "sweep", "states.csv")
    with open(statesCsv, "w") as f:
        f.write("mu,phi,gammaHat\n" + "".join(f"{MU:g},{p:g},{r:g}\n" for p, r in states))
    sweepCommand = [os.path.join(b, "granularSweep"), "--states", statesCsv,
                    "-e", RESTITUTION, "-N", cfg["particles"], "--strain", cfg["strain"],
                    f"--engine-args=--transient,{cfg['transient']}", "--jobs", 1,
                    "--engine", os.path.join(b, "granularShear"), "-o", sweepCsv]
    print("  " + " ".join(map(str, sweepCommand)), file=sys.stderr)
    subprocess.run(["nice", "-n", "5"] + [str(c) for c in sweepCommand], check=True)
    progress.end()
    with open(sweepCsv) as f:
        sweepRows = list(csv.DictReader(f))
    sweepWall = sum(float(r["wallTime"]) for r in sweepRows)

    progress.begin(steps[1][0])
    fitDir = os.path.join(out, "fit")
    coeffsFile = os.path.join(fitDir, "granularRheologyCoeffs")
    if not (os.path.exists(coeffsFile) and os.path.getmtime(coeffsFile) > os.path.getmtime(sweepCsv)):
        run([os.path.join(b, "granularFit"), sweepCsv, "--mu", MU] + cfg["fit"] + ["--no-plots", "-o", fitDir],
            os.path.join(out, "fit.log"))
        progress.end()
    else:
        progress.end(skipped=True)
    fitted = read_coefficients(coeffsFile)

    # 2. DEM chutes: the committed runs (dem/) or new ones.
    dem = {}
    for h, a, t in chutes:
        progress.begin(steps[2 + len(dem)][0])
        n = f"h{h}a{a}t{t}"
        src = os.path.join(here, "dem") if mode == "full" else None
        if src and os.path.exists(os.path.join(src, n + ".json")):
            base = os.path.join(src, n)
            progress.end(skipped=True)
        else:
            base = os.path.join(out, "dem", n)
            os.makedirs(os.path.dirname(base), exist_ok=True)
            if not os.path.exists(base + ".json"):
                before = children_cpu()
                run([os.path.join(b, "granularChute"), "--angle", a, "--height", h, "--time", t, "--threads", 1,
                     "--quiet", "--json", base + ".json", "--csv", base + ".csv", "--profiles", base + "-p.csv"]
                    + cfg["chuteArgs"],
                    base + ".log")
                with open(base + ".time", "w") as f:
                    f.write(f"{children_cpu() - before:.2f} nan\n")
            progress.end()
        dem[(h, a)] = dict(name=n, **read_chute(base), cpu=float(open(base + ".time").read().split()[0]), t=t,
                           source=os.path.relpath(base, root))

    # The bulk bins' stress ratios, phi and rate.
    for key, c in dem.items():
        c["ratioChute"] = statistics.mean(row["sigma_zz"] / row["p"] for row in c["bulk"])
        c["ratioYYChute"] = statistics.mean(row["sigma_yy"] / row["p"] for row in c["bulk"])
        c["phiBulk"] = statistics.median(row["phi"] for row in c["bulk"])
        c["gammaHatBulk"] = statistics.median(row["shear_rate"] for row in c["bulk"]) * GAMMAHAT_PER_RATE

    # 3. Simple shear at each chute's bulk state (phi, gammaHat): normal-stress ratios.
    for i, (key, c) in enumerate(dem.items()):
        progress.begin(steps[2 + len(chutes) + i][0])
        base = os.path.join(out, "shear", f"{c['name']}-phi{c['phiBulk']:.3f}-g{c['gammaHatBulk']:.2e}")
        os.makedirs(os.path.dirname(base), exist_ok=True)
        if not os.path.exists(base + ".json"):
            cpu = run([os.path.join(b, "granularShear"), "--phi", f"{c['phiBulk']:.4f}", "--shear-rate",
                       f"{c['gammaHatBulk']:.4e}", "--mu", MU, "--contact", "hooke", "--restitution", RESTITUTION,
                       "--particles", cfg["shearParticles"], "--strain", cfg["shearStrain"], "--transient", 1 if
                       mode == "full" else 0.5, "--threads", 1, "--quiet", "--json", base + ".tmp.json", "--csv",
                       base + ".csv"], base + ".log")
            series = list(csv.DictReader(open(base + ".csv")))
            transient = 1 if mode == "full" else 0.5
            steady = [s for s in series if float(s["strain"]) >= transient]
            shear = json.load(open(base + ".tmp.json"))
            res = dict(cpu=cpu, samples=len(steady),
                       ratioZZ=statistics.mean(float(s["sigma_zz"]) for s in steady) /
                       statistics.mean(float(s["p"]) for s in steady),
                       ratioYY=statistics.mean(float(s["sigma_yy"]) for s in steady) /
                       statistics.mean(float(s["p"]) for s in steady),
                       ratioXX=statistics.mean(float(s["sigma_xx"]) for s in steady) /
                       statistics.mean(float(s["p"]) for s in steady),
                       eta=shear["results"]["eta"]["mean"], pHat=shear["results"]["p"]["mean"],
                       I=shear["results"]["inertial_number"])
            write_json(base + ".json", res)
            os.remove(base + ".tmp.json")
            progress.end()
        else:
            progress.end(skipped=True)
        c["shear"] = json.load(open(base + ".json"))

    # 4. Continuum: layerFlowProfile (both constant sets, both mappings) and OpenFOAM (both sets, p mapping).
    env = None
    if useOpenFOAM:
        env = openfoam_environment(root)
    sets = {"fit": fitted, "paper": None}
    limits = {}
    for name, consts in sets.items():
        _, comments, _ = layer_flow(b, consts, "law", "--p", 100, "--gamma-dot", 10)
        m = re.search(r"etaS = ([-0-9.e+]+), etaS \+ alpha1 = ([-0-9.e+]+)", comments[0])
        limits[name] = (float(m.group(1)), float(m.group(2)))
    for i, (key, c) in enumerate(dem.items()):
        progress.begin(steps[2 + 2 * len(chutes) + i][0])
        h, a = key
        r = c["summary"]["results"]
        H = r["height"] * D
        rho = RHO_S * r["bulk_phi"]
        c["continuum"] = {}
        for name, consts in sets.items():
            # eta vs sigma_zz: the continuum's p is the chute's sigma_zz, the law evaluated at p / r
            # (layerFlowProfile --normal-stress-ratio, the model's normalStressRatio entry).
            for mapping, ratio in (("p", 1.0), ("szz", c["shear"]["ratioZZ"])):
                try:
                    rows, _, cpu = layer_flow(b, consts, "--rho", rho, "--gravity", G, "--height", H,
                                              "--points", 4001, "--normal-stress-ratio", ratio, "chute",
                                              "--angle", a)
                except subprocess.CalledProcessError as e:
                    c["continuum"][(name, mapping, "layerFlow")] = dict(error=e.stderr.strip())
                    continue
                z = [row["z"] for row in rows]
                # phi of the continuum solution: the inverse pressure law at its own p and gammaDot
                flowing = [row for row in rows[:-1] if row["gammaDot"] > 0]
                law = []
                if flowing:
                    law, _, _ = layer_flow(b, consts, "--normal-stress-ratio", ratio, "law",
                                           "--p", ",".join(f"{row['p']:.10g}" for row in flowing),
                                           "--gamma-dot", ",".join(f"{row['gammaDot']:.10g}" for row in flowing))
                c["continuum"][(name, mapping, "layerFlow")] = dict(
                    z=z, u=[row["u"] for row in rows], I=[row["I"] for row in rows],
                    zPhi=[row["z"] for row in flowing], phi=[row["phi"] for row in law], surface=rows[-1]["u"],
                    cpu=cpu, normalStressRatio=ratio)
            if useOpenFOAM:
                endTime = 2.0 if h <= 10 else 4.0
                try:
                    s = openfoam_chute(os.path.join(out, "openfoam"), f"{c['name']}-{name}", H, a, G, rho,
                                       coeffsFile if consts else None, endTime, env)
                    c["continuum"][(name, "p", "OpenFOAM")] = s
                except RuntimeError as e:
                    c["continuum"][(name, "p", "OpenFOAM")] = dict(error=str(e))
                if consts and (h, a) in cfg.get("openfoamSigmaZZ", []):
                    # The model-level check of the mapping: the entry normalStressRatio, our fit.
                    try:
                        s = openfoam_chute(os.path.join(out, "openfoam"), f"{c['name']}-{name}-szz", H, a, G, rho,
                                           coeffsFile, endTime, env, normalStressRatio=c["shear"]["ratioZZ"])
                        c["continuum"][(name, "szz", "OpenFOAM")] = s
                    except RuntimeError as e:
                        c["continuum"][(name, "szz", "OpenFOAM")] = dict(error=str(e))
            # phi of the law at the DEM's local p and gammaDot
            bulk = c["bulk"]
            law, _, _ = layer_flow(b, consts, "law", "--p", ",".join(f"{row['p'] * STRESS_UNIT:.10g}" for row in bulk),
                                   "--gamma-dot", ",".join(f"{max(row['shear_rate'], 0) * RATE_UNIT:.10g}"
                                                           for row in bulk))
            c.setdefault("phiLaw", {})[name] = [row["phi"] for row in law]
        progress.end()

    results = dict(mode=mode, fitted=fitted, limits=limits, sweepStates=len(sweepRows), sweepWall=sweepWall,
                   chutes=[])
    import report as reportModule
    reportModule.write(report_dir=report, out=out, dem=dem, results=results, cfg=cfg, useOpenFOAM=useOpenFOAM,
                 units=dict(D=D, RHO_S=RHO_S, G=G, K_SI=K_SI, STRESS_UNIT=STRESS_UNIT, RATE_UNIT=RATE_UNIT,
                            VELOCITY_UNIT=VELOCITY_UNIT, GAMMAHAT_PER_RATE=GAMMAHAT_PER_RATE, K=K))
    print(f"chain: done in {time.time() - progress.start:.0f} s; {report}/results.md", file=sys.stderr)
    if args.tolerance is not None:
        return reportModule.check(dem, args.tolerance)
    return 0


if __name__ == "__main__":
    sys.exit(main())
