#!/usr/bin/python3
"""Speed against error per scene; called by ./run.

Each scene in both models, from the tutorials, at the DEM's state, one after the other in one
session (the machine's load is written with the table):

  silo16, silo6  the DEM silo at D = 16 d and 6 d (validation/demSilo): interFoam
                 (tutorials/silo, as validation/demToContinuum/silo runs it) and Euler-Euler
                 (tutorials/twoPhaseEulerFoam/silo); the answer W against the DEM's. Both
                 start from a filled silo at rest; CPU to the end of the window (0.35 s).
  chute          the chain's h = 20 d DEM chute at 24 deg: interFoam (tutorials/chute as the
                 chain runs it, eta against sigma_zz through normalStressRatio) and
                 Euler-Euler (tutorials/twoPhaseEulerFoam/chute, as
                 validation/demToContinuum/chuteEulerEuler runs it), both with the chain's
                 fitted constants, the DEM's mass height and the same normalStressRatio; the
                 answer the surface velocity (and the bulk phi, which only the Euler-Euler
                 model predicts). CPU to the first write from which the velocity changes by
                 less than 1 % between writes 0.5 s apart (interFoam from rest, Euler-Euler
                 from the tutorial's Bagnold profile: each tutorial's start).
  shearCell      simple shear at the DEM state phi 0.57, gammaHat 1e-3 of the chain's sweep:
                 Euler-Euler (tutorials/twoPhaseEulerFoam/shearCell) at fixed volume predicts
                 the pressure and the stress ratio; the incompressible model
                 (tutorials/shearCell/interFoam at this state, no gravity) needs the pressure
                 given (the DEM's, on the plate) and answers the stress ratio (and the law's
                 phi as a diagnostic). CPU to the end of each tutorial's run.

Every case writes summary.json and is skipped when it exists.
"""

import argparse
import math
import os
import re
import shutil
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
continuum = os.path.join(root, "validation", "demToContinuum")
for folder in (continuum, os.path.join(continuum, "silo"), os.path.join(continuum, "chute"),
               os.path.join(continuum, "chuteEulerEuler"), os.path.join(root, "tutorials", "tools")):
    sys.path.insert(0, folder)
from common import (Progress, binding_line, cpu_model, cpu_until, fresh_case, openfoam_environment,  # noqa: E402
                    run, set_entries, time_step_record, write_json)
import chain  # noqa: E402
import chute as chuteEE  # noqa: E402
import foamCase  # noqa: E402
import silo  # noqa: E402

COEFFS = os.path.join(continuum, "chute", "fit", "granularRheologyCoeffs")
SCENES = ("silo16", "silo6", "chute", "shearCell")


def silo_scene(D, work, env):
    dem = silo.dem_runs(os.path.join(root, "validation", "demSilo", "runs"))[D]
    width = float(dem["input"]["width"])
    args = argparse.Namespace(dx=1.0, fall=20.0, fill_ratio=3.0, nu_max=10.0, window=(0.15, 0.35))
    caseArgs, narrowed = silo.mesh_for(D, width, args)
    Wdem = dem["results"]["W"]["mean"] * silo.RATE_UNIT
    inter = silo.continuum_silo(work, D, narrowed, silo.RHO_S * dem["results"]["phi_bulk"], COEFFS, caseArgs, env)
    interCase = os.path.join(work, f"D{D:g}-fit-dx{caseArgs.dx:g}")
    if "timeStep" not in inter:
        inter["timeStep"] = time_step_record(os.path.join(interCase, "log.interFoam"))
        write_json(os.path.join(interCase, "summary.json"), inter)
    ee = silo.euler_silo(work, D, width, Wdem, args, env)
    rows = []
    for model, r in (("interFoam", inter), ("Euler-Euler", ee)):
        if "error" in r:
            rows.append(dict(model=model, failed=f"failed at t = {r['failedAt']:.4g} s: {r['error']}", cpu=r["cpu"],
                             timeStep=r["timeStep"]))
            continue
        rows.append(dict(model=model, answer=f"W {r['W']:.3g} kg/(m s)", error=f"{100 * (r['W'] / Wdem - 1):+.1f} %",
                         simulated=0.37, cpu=r["cpu"], timeStep=r["timeStep"]))
    return dict(scene=f"silo, D = {D:g} d", dem=f"W {Wdem:.3g} kg/(m s)",
                given="the geometry and the grains (both)", rows=rows,
                answers="W (both); phi across the orifice (Euler-Euler only)")


def chute_scene(work, env):
    angle = 24
    dem = chuteEE.dem_state(angle)
    ratio = foamCase.read_parameters(os.path.join(chuteEE.TUTORIAL, "constant", "caseParameters"))["normalStressRatio"]
    H = dem["summary"]["results"]["height"] * chain.D
    rho = chain.RHO_S * dem["phiBulk"]
    inter = chain.openfoam_chute(work, f"chute{angle}-interFoam", H, angle, chain.G, rho, COEFFS, 4.0, env,
                                 normalStressRatio=ratio)
    interLog = os.path.join(work, f"chute{angle}-interFoam", "log.interFoam")
    steady = chuteEE.first_steady(inter["history"], 0.01)
    usDem = dem["summary"]["results"]["surface_velocity"] * chain.VELOCITY_UNIT
    args = argparse.Namespace(cell=0.5, air=10.0, segment=2.0, write_interval=0.5, max_change=0.01, max_time=30.0)
    ee = chuteEE.euler_chute(work, angle, dem, args, env)
    rows = [dict(model="interFoam", answer=f"u_s {inter['surface']:.3f} m/s",
                 error=f"{100 * (inter['surface'] / usDem - 1):+.1f} %", simulated=steady,
                 cpu=None if steady is None else cpu_until([interLog], steady), cpuTotal=inter["cpu"],
                 timeStep=time_step_record(interLog)),
             dict(model="Euler-Euler", answer=f"u_s {ee['surface']:.3f} m/s, phi {ee['phiBulk']:.4f}",
                  error=f"{100 * ee['surfaceError']:+.1f} %, phi {ee['phiBulkError']:+.4f}", simulated=ee["steadyFrom"],
                  cpu=ee["cpuToSteady"], cpuTotal=ee["cpu"],
                  timeStep=dict(steps=ee["steps"], meanDeltaT=ee["meanDeltaT"], binding=ee["binding"]))]
    return dict(scene=f"chute, h = 20 d, {angle} deg", dem=f"u_s {usDem:.3f} m/s, phi {dem['phiBulk']:.4f}",
                given="angle, mass of grains per area (both); normalStressRatio %g" % ratio, rows=rows,
                answers="u(z) (both); phi(z) (Euler-Euler only)")


def middle_mean(case, names):
    """Means over the middle half of the gap of the latest write's fields (names: key -> field;
    axis: the gap's direction)."""
    t, latest = foamCase.time_directories(case)[-1]
    centres = foamCase.read_internal_field(os.path.join(latest, "C"))
    n = len(centres)
    axis = 2 if "z" in names.get("axis", "y") else 1
    height = max(c[axis] for c in centres) + min(c[axis] for c in centres)
    middle = [i for i, c in enumerate(centres) if 0.25 * height < c[axis] < 0.75 * height]
    out = {}
    for key, name in names.items():
        if key == "axis":
            continue
        values = foamCase.read_internal_field(os.path.join(latest, name), n)
        out[key] = sum(values[i] for i in middle) / len(middle)
    return t, out


def shear_scene(work, env):
    eeSource = os.path.join(root, "tutorials", "twoPhaseEulerFoam", "shearCell")
    p = foamCase.read_parameters(os.path.join(eeSource, "constant", "caseParameters"))
    gammaDot = p["gammaHat"] * math.sqrt(p["k"] / (p["rhoS"] * p["d"])) / p["d"]
    topVelocity = gammaDot * p["height"]
    # Euler-Euler: the tutorial as shipped (the DEM state)
    case = os.path.join(work, "shearCell-eulerEuler")
    ee = fresh_case(case, eeSource)
    if not ee:
        cpu = 0.0
        shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
        for app in (["blockMesh"], ["setFields"], ["setExprFields"], ["twoPhaseEulerFoam"],
                    ["postProcess", "-func", "writeCellCentres", "-latestTime"]):
            cpu += run(app, os.path.join(case, "log." + app[0]), cwd=case, env=env)
        log = os.path.join(case, "log.checkStress")
        run(["./checkStress", "--p-tolerance", 100, "--eta-tolerance", 100, "--max-spread", 100], log, cwd=case, env=env)
        line = open(log).read()
        ee = dict(p=float(re.search(r"p_s ([-0-9.e+]+) Pa", line).group(1)),
                  eta=float(re.search(r"tau/p_s ([-0-9.e+]+)", line).group(1)),
                  t=float(re.search(r"t = ([-0-9.e+]+) s", line).group(1)), cpu=cpu,
                  timeStep=time_step_record(os.path.join(case, "log.twoPhaseEulerFoam")))
        write_json(os.path.join(case, "summary.json"), ee)
    # interFoam: tutorials/shearCell/interFoam at the DEM state, the pressure given on the plate
    case = os.path.join(work, "shearCell-interFoam")
    inter = fresh_case(case, os.path.join(root, "tutorials", "shearCell", "interFoam"))
    if not inter:
        set_entries(os.path.join(case, "constant", "caseParameters"), dict(
            d=f"{p['d']:g}", rhoS=f"{p['rhoS']:g}", k=f"{p['k']:.10g}", rhoBulk=f"{p['rhoS'] * p['phi']:.10g}",
            height=f"{p['height']:.10g}", topPressure=f"{p['demP']:.10g}", topVelocity=f"{topVelocity:.10g}",
            gravity="0", nCells=f"{int(p['nCells'])}"))
        shutil.copy(COEFFS, os.path.join(case, "constant", "granularRheologyCoeffs"))
        tp = os.path.join(case, "constant", "transportProperties")
        text = open(tp).read()
        text, n = re.subn(r"^(\s*)mu\s+\$mu;", r'\1#include "granularRheologyCoeffs"', text, flags=re.M)
        assert n == 1
        text, n = re.subn(r"^(\s*)nuMax(\s+)", r"\1writeFields on;\n\1nuMax\2", text, count=1, flags=re.M)
        assert n == 1
        open(tp, "w").write(text)
        cpu = 0.0
        shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
        for app in (["blockMesh"], ["interFoam"], ["postProcess", "-func", "writeCellCentres", "-latestTime"]):
            cpu += run(app, os.path.join(case, "log." + app[0]), cwd=case, env=env)
        t, m = middle_mean(case, dict(axis="z", eta="eta.nu1", phi="solidFraction.nu1", p="p"))
        inter = dict(eta=m["eta"], phi=m["phi"], p=m["p"], t=t, cpu=cpu,
                     timeStep=time_step_record(os.path.join(case, "log.interFoam")))
        write_json(os.path.join(case, "summary.json"), inter)
    rows = [dict(model="interFoam", answer=f"eta {inter['eta']:.4f} (law's phi {inter['phi']:.4f})",
                 error=f"eta {100 * (inter['eta'] / p['demEta'] - 1):+.1f} % (phi {inter['phi'] - p['phi']:+.4f})",
                 simulated=inter["t"], cpu=inter["cpu"], timeStep=inter["timeStep"]),
            dict(model="Euler-Euler", answer=f"p {ee['p']:.4g} Pa, eta {ee['eta']:.4f}",
                 error=f"p {100 * (ee['p'] / p['demP'] - 1):+.1f} %, eta {100 * (ee['eta'] / p['demEta'] - 1):+.1f} %",
                 simulated=ee["t"], cpu=ee["cpu"], timeStep=ee["timeStep"])]
    return dict(scene=f"shear cell, phi {p['phi']:g}, gammaHat {p['gammaHat']:g}",
                dem=f"p {p['demP']:.4g} Pa, eta {p['demEta']:.4f}",
                given="interFoam: the DEM's p (on the plate) and the plate's velocity; Euler-Euler: phi and the "
                      "plate's velocity", rows=rows,
                answers="interFoam: eta (and the law's phi); Euler-Euler: p and eta")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenes", nargs="+", default=list(SCENES), choices=SCENES)
    parser.add_argument("--output", default=os.path.join(here, "output"), help="OpenFOAM cases (resumable)")
    parser.add_argument("--report-dir", default=here)
    args = parser.parse_args()
    env = openfoam_environment(root)
    os.makedirs(args.output, exist_ok=True)
    functions = dict(silo16=lambda: silo_scene(16.0, args.output, env), silo6=lambda: silo_scene(6.0, args.output, env),
                     chute=lambda: chute_scene(args.output, env), shearCell=lambda: shear_scene(args.output, env))
    estimates = dict(silo16=300, silo6=300, chute=600, shearCell=200)
    progress = Progress([(s, estimates[s]) for s in args.scenes])
    loads = []
    scenes = []
    for s in args.scenes:
        progress.begin(s)
        loads.append(os.getloadavg()[0])
        scenes.append(functions[s]())
        progress.end()
    loads.append(os.getloadavg()[0])
    write_report(args, scenes, loads)


def write_report(args, scenes, loads):
    lines = ["# Speed against error per scene", "",
             f"Written by `validation/speedAgainstError/run` on {cpu_model()}, {os.cpu_count()} logical CPUs (shared: "
             f"load average {min(loads):.1f}-{max(loads):.1f} over the session that wrote this table); every OpenFOAM "
             "run one process at nice 10. Cases resumed from `output/` keep the CPU time of the session that ran "
             "them, beside whatever ran then (README.md: when and at what load). CPU: the runs' own processes (mesh, "
             "set-up, solver). "
             "Time step: the mean and the fraction of steps in which each Courant number was the largest (`Co`: "
             "the mixture's or the phase's flux; `Ur`: the phases' relative flux, 'Max Ur Courant Number'; "
             "`interface Co`: interFoam's alpha).", "",
             "| scene | DEM | model | given | answer | error against the DEM | simulated s (to steady) | CPU s | "
             "Euler-Euler / interFoam CPU | steps | mean dt [s] | step set by |",
             "|---|---|---|---|---|---|---:|---:|---:|---:|---:|---|"]
    for sc in scenes:
        inter = next((r for r in sc["rows"] if r["model"] == "interFoam"), None)
        for r in sc["rows"]:
            ts = r["timeStep"]
            ratio = ""
            if r["model"] == "Euler-Euler" and inter and inter.get("cpu") and r.get("cpu"):
                ratio = f"{r['cpu'] / inter['cpu']:.1f}"
            given = sc["given"]
            if "failed" in r:
                lines.append(f"| {sc['scene']} | {sc['dem']} | {r['model']} | {given} | {r['failed']} | — | — | "
                             f"{r['cpu']:.0f} | | {ts['steps']} | {ts['meanDeltaT']:.3g} | {binding_line(ts)} |")
                continue
            cpu = "not steady" if r.get("cpu") is None else f"{r['cpu']:.0f}"
            if r.get("cpuTotal"):
                cpu += f" (run: {r['cpuTotal']:.0f})"
            simulated = "not steady" if r.get("simulated") is None else f"{r['simulated']:g}"
            lines.append(f"| {sc['scene']} | {sc['dem']} | {r['model']} | {given} | {r['answer']} | {r['error']} | "
                         f"{simulated} | {cpu} | {ratio} | {ts['steps']} | {ts['meanDeltaT']:.3g} | "
                         f"{binding_line(ts)} |")
    lines += ["", "What each model answers:", ""]
    lines += [f"- {sc['scene']}: {sc['answers']}." for sc in scenes]
    silo16 = next((sc for sc in scenes if sc["scene"].startswith("silo, D = 16")), None)
    if silo16:
        i, e = silo16["rows"]
        if i.get("cpu") and e.get("cpu") and "failed" not in e:
            ratio = e["cpu"] / i["cpu"]
            lines += ["", f"Goal (the Euler-Euler silo within 20 times the interFoam silo's CPU time, D = 16 d): "
                      f"{ratio:.1f} times: {'met' if ratio <= 20 else 'NOT met'}."]
    with open(os.path.join(args.report_dir, "results.md.tmp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(os.path.join(args.report_dir, "results.md.tmp"), os.path.join(args.report_dir, "results.md"))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
