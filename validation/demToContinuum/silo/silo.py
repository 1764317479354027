#!/usr/bin/python3
"""DEM-to-continuum for the silo; called by ./run.

  the DEM silos of validation/demSilo (granularSilo: quasi-2-D slab, rough
  frozen walls and floor, orifice D, fill kept constant by re-insertion)
  -> the incompressible OpenFOAM silo (tutorials/silo, interFoam) at the
     same geometry in grain diameters, with the constants fitted from simple
     shear at the DEM's contact law (validation/demToContinuum/chute/fit: the
     chute's sweep, the same Silbert contact as the silo) and with the
     paper's constants, and the Euler-Euler silo
     (tutorials/twoPhaseEulerFoam/silo: the pressure law as the grains'
     equation of state, so that they dilate) with the fitted constants
     (--model interFoam|eulerEuler|both)
  -> W(D), the 2-D Beverloo C and k, and phi and the velocity across the
     orifice, side by side -> results.md + PNGs.

Units: the DEM is in Silbert's units (m = d = g = 1, K = k_n d/(m g) = 2e5);
the continuum runs in SI with d = 1 mm, rhoS = 2500 kg/m3, g = 9.81 m/s2 and
k = K m g/d, so that every dimensionless group is the DEM's. W is compared as
the dimensionless Beverloo rate W / (rho_b sqrt(g) D^(3/2)) and in kg/(m s)
at d = 1 mm; the continuum's rho_b is the DEM's bulk density.

The continuum silo cannot refill, so it is filled three times higher than
wide (the DEM keeps its fill at its own height by re-insertion): the rate
is independent of the fill there (tutorials/silo/beverloo.md) and W is
averaged over a window in which the fill drops by less than 15 %.

Every case writes summary.json when done and is skipped when it exists.
"""

import argparse
import csv
import glob
import json
import math
import os
import re
import shutil
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.dirname(here))
from common import (Progress, binding_line, children_cpu, fresh_case, openfoam_environment,  # noqa: E402
                    platform_line, run, set_entries, time_step_record, write_json)

sys.path.insert(0, os.path.join(root, "tutorials", "tools"))
import foamCase  # noqa: E402

K = 2e5
MU = 0.5
D_SI, RHO_S, G = 1e-3, 2500.0, 9.81
MASS = RHO_S * math.pi * D_SI ** 3 / 6
K_SI = K * MASS * G / D_SI
RATE_UNIT = MASS / (math.sqrt(D_SI / G) * D_SI)  # kg/(m s) per m/(d sqrt(d/g))
EULER_TUTORIAL = os.path.join(root, "tutorials", "twoPhaseEulerFoam", "silo")


def dem_runs(folder):
    """The DEM silos: {D: summary} from validation/demSilo (granularSilo JSON per orifice),
    with the orifice profiles (x, phi, vz in chute units) added."""
    runs = {}
    for path in sorted(glob.glob(os.path.join(folder, "D*.json"))):
        s = json.load(open(path))
        if "results" not in s or "input" not in s:
            continue
        profiles = path[:-len(".json")] + "-profiles.csv"
        with open(profiles) as f:
            s["profile"] = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
        s["path"] = os.path.relpath(path, root)
        runs[float(s["input"]["orifice"])] = s
    return runs


def continuum_silo(work, D, width, rhoBulk, coeffsFile, args, env):
    """The tutorial silo at orifice D, width (both in d) and bulk density; returns its summary."""
    name = f"D{D:g}-{'fit' if coeffsFile else 'paper'}-dx{args.dx:g}"
    case = os.path.join(work, name)
    done = os.path.join(case, "summary.json")
    summary = fresh_case(case, os.path.join(root, "tutorials", "silo"),
                         ignore=shutil.ignore_patterns("beverloo*", "convergence*", "*.png", "*.md"))
    if summary:
        return summary
    dx = args.dx * D_SI
    fill = args.fill_ratio * width * D_SI
    set_entries(os.path.join(case, "constant", "caseParameters"), dict(
        d=f"{D_SI:g}", rhoS=f"{RHO_S:g}", k=f"{K_SI:.10g}", mu=f"{MU:g}", rhoBulk=f"{rhoBulk:.10g}",
        gravity=f"{G:g}", orifice=f"{D * D_SI:.10g}", width=f"{width * D_SI:.10g}", fill=f"{fill:.10g}",
        height=f"{fill + 0.1 * width * D_SI:.10g}", fallHeight=f"{args.fall * D_SI:.10g}", dx=f"{dx:.10g}",
        nuMax=f"{args.nu_max:g}"))
    tp = os.path.join(case, "constant", "transportProperties")
    text = open(tp).read()
    # The model's own solid fraction (inverse pressure law at the local p and gammaDot) is written:
    # the incompressible solver does not use it, the report compares it with the DEM's at the orifice.
    text, n = re.subn(r"^(\s*)nuMax(\s+)\$nuMax;", r"\g<0>\n\1writeFields\2on;", text, flags=re.M)
    assert n == 1
    if coeffsFile:
        shutil.copy(coeffsFile, os.path.join(case, "constant", "granularRheologyCoeffs"))
        text, n = re.subn(r"^(\s*)mu\s+\$mu;", r'\1#include "granularRheologyCoeffs"', text, flags=re.M)
        assert n == 1
    open(tp, "w").write(text)
    t0, t1 = args.window
    set_entries(os.path.join(case, "system", "controlDict"),
                dict(endTime=f"{t1 + 0.02:g}", writeInterval=f"{(t1 - t0) / 4:g}"))
    cpu = run(["./Allrun.pre"], os.path.join(case, "log.Allrun.pre"), cwd=case, env=env)
    for app in (["setFields"], ["interFoam"], ["postProcess", "-func", "writeCellCentres"]):
        cpu += run(app, os.path.join(case, "log." + app[0]), cwd=case, env=env)
    check = os.path.join(case, "log.checkFlowRate")
    cpu += run(["./checkFlowRate", "--window", t0, t1, "--max-spread", 1.0], check, cwd=case, env=env)
    line = open(check).read()
    W = float(re.search(r"W = ([-0-9.e+]+) kg", line).group(1))
    spread = float(re.search(r"spread ([-0-9.e+]+) %", line).group(1)) / 100
    summary = dict(D=D, width=width, dx=args.dx, constants="fit" if coeffsFile else "paper", W=W, spread=spread,
                   rhoBulk=rhoBulk, cpu=cpu, profile=orifice_profile(case, D, width, dx, t0, t1))
    write_json(done, summary)
    return summary


def orifice_profile(case, D, width, dx, t0, t1):
    """Time-averaged alpha and vertical velocity (m/s) of the two cell rows next to the
    orifice plane (y = 0), against x - centre in d, over the writes in [t0, t1]."""
    times = [(t, p) for t, p in foamCase.time_directories(case) if t0 - 1e-9 <= t <= t1 + 1e-9]
    centres = foamCase.read_internal_field(os.path.join(times[-1][1], "C"))
    rows = [i for i, c in enumerate(centres) if abs(abs(c[1]) - dx / 2) < dx / 4
            and abs(c[0] - width * D_SI / 2) < D * D_SI / 2]
    xs = sorted({round(centres[i][0], 6) for i in rows})
    alpha = {x: 0.0 for x in xs}
    flux = {x: 0.0 for x in xs}
    phiLaw = {x: 0.0 for x in xs}
    massLaw = {x: 0.0 for x in xs}
    for _, path in times:
        a = foamCase.read_internal_field(os.path.join(path, "alpha.grains"))
        U = foamCase.read_internal_field(os.path.join(path, "U"))
        phi = foamCase.read_internal_field(os.path.join(path, "solidFraction.nu1"), len(a))
        for i in rows:
            x = round(centres[i][0], 6)
            w = 1 / (2 * len(times))
            alpha[x] += a[i] * w
            flux[x] += a[i] * U[i][1] * w
            phiLaw[x] += a[i] * phi[i] * w
            massLaw[x] += a[i] * phi[i] * U[i][1] * w
    return [dict(x=(x - width * D_SI / 2) / D_SI, alpha=alpha[x],
                 vz=flux[x] / alpha[x] if alpha[x] > 1e-6 else 0.0,
                 phiLaw=phiLaw[x], massFluxLaw=massLaw[x]) for x in xs]


# The time averages over the window that the orifice profiles of the Euler-Euler silo are made of:
# fieldAverage over every time step (writes every 0.01 s would sample the bursts of the discharge;
# this averages them, and the mean face flux alphaRhoPhi at the orifice sums to the W checkFlowRate
# reports, which the summary checks).
WINDOW_AVERAGE = """
    windowAverage
    {
        type            fieldAverage;
        libs            ("libfieldFunctionObjects.so");
        timeStart       %(t0)g;
        timeEnd         %(t1)g;
        writeControl    writeTime;
        fields
        (
            alpha.particles { mean on; prime2Mean off; base time; }
            U.particles { mean on; prime2Mean off; base time; }
            alphaRhoPhi.particles { mean on; prime2Mean off; base time; }
        );
    }
"""


def euler_silo(work, D, width, demW, args, env, maxCo=None, dx=None, headroom=None, startUpMaxCo=None,
               startUpTime=None, refinement=0, refinementSize=None, coeffs=None):
    """tutorials/twoPhaseEulerFoam/silo at orifice D and width (both in d), the DEM's W [kg/(m s)]
    as its reference, cells of about dx d (setMeshCounts: whole cells across the orifice and beside
    it), the discharge's maxCo, the start's startUpMaxCo and its end startUpTime [s] (None: the
    tutorial's; its runSolver runs the start, then the discharge), the silo's height above the fill in widths (None: the tutorial's
    0.2), the halvings of the cells around the orifice (the tutorial's orificeRefinement) in a box of refinementSize
    orifice widths (orificeRefinementSize; None: the tutorial's), coeffs = (tag, granularRheologyCoeffs file)
    instead of the tutorial's constants (None: the tutorial's, the chute chain's fit); returns its summary."""
    dx = args.dx if dx is None else dx
    # the steps: the tutorial's where not given; a value equal to the tutorial's is the same case
    tutorial = tutorial_steps()
    given = dict(maxCo=maxCo, startUpMaxCo=startUpMaxCo, startUpTime=startUpTime)
    changed = {k: v for k, v in given.items() if v is not None and abs(v - tutorial[k]) >= 1e-12}
    steps = dict(tutorial, **changed)
    name = f"D{D:g}-eulerEuler-dx{dx:g}" + "".join(f"-{k}{v:g}" for k, v in changed.items()) + \
        ("" if headroom is None else f"-headroom{headroom:g}") + (f"-orificeRefinement{refinement}" if refinement else "") + \
        ("" if refinementSize is None or abs(refinementSize - tutorial_parameter("orificeRefinementSize")) < 1e-12
         else f"-size{refinementSize:g}") + ("" if coeffs is None else f"-{coeffs[0]}")
    case = os.path.join(work, name)
    t0, t1 = args.window
    if os.path.exists(os.path.join(case, "summary.json")):
        return json.load(open(os.path.join(case, "summary.json")))
    cpuFile = os.path.join(case, "cpu.json")
    failedFile = os.path.join(case, "failed.json")
    if os.path.exists(failedFile):  # kept: a rerun does not repeat a failure (delete the case to retry)
        return json.load(open(failedFile))
    if not os.path.exists(cpuFile):  # not solved yet (a solved case is only post-processed again)
        fresh_case(case, EULER_TUTORIAL)
        if coeffs is not None:
            shutil.copy(coeffs[1], os.path.join(case, "constant", "granularRheologyCoeffs"))
        fill = args.fill_ratio * width * D_SI
        set_entries(os.path.join(case, "constant", "caseParameters"), dict(
            orifice=f"{D * D_SI:.10g}", width=f"{width * D_SI:.10g}", fill=f"{fill:.10g}",
            height=f"{fill + (headroom or 0.2) * width * D_SI:.10g}", fallHeight=f"{args.fall * D_SI:.10g}",
            dx=f"{dx * D_SI:.10g}", demW=f"{demW:.10g}", orificeRefinement=str(refinement),
            **({} if refinementSize is None else dict(orificeRefinementSize=f"{refinementSize:g}")),
            **{k: f"{v:g}" for k, v in changed.items() if k != "maxCo"}))
        controlDict = os.path.join(case, "system", "controlDict")
        set_entries(controlDict, dict(endTime=f"{t1 + 0.02:g}", writeInterval=f"{(t1 - t0) / 4:g}",
                                      **{k: f"{v:g}" for k, v in changed.items() if k == "maxCo"}))
        text = open(controlDict).read()
        text, n = re.subn(r"^functions\s*\{", lambda m: m.group(0) + WINDOW_AVERAGE % dict(t0=t0, t1=t1), text,
                          flags=re.M)
        assert n == 1
        open(controlDict, "w").write(text)
        cpu = run(["./Allrun.pre"], os.path.join(case, "log.Allrun.pre"), cwd=case, env=env)
        logs = solver_logs(case)
        before = children_cpu()
        try:
            cpu += run(["./runSolver"], os.path.join(case, "log.runSolver"), cwd=case, env=env)
        except RuntimeError:
            failure = solver_failure(*logs)
            failure.update(D=D, width=width, dx=dx, headroom=headroom or 0.2, refinement=refinement, **steps,
                           cpu=cpu + children_cpu() - before, timeStep=time_step_record(*logs))
            write_json(failedFile, failure)
            return failure
        cpu += run(["postProcess", "-func", "writeCellCentres", "-time", f"{t1:g}"],
                   os.path.join(case, "log.postProcess"), cwd=case, env=env)
        write_json(cpuFile, dict(cpu=cpu))
    cpu = json.load(open(cpuFile))["cpu"]
    check = os.path.join(case, "log.checkFlowRate")
    run(["./checkFlowRate", "--window", t0, t1, "--max-spread", 1.0, "--tolerance", 100], check, cwd=case, env=env)
    line = open(check).read()
    W = float(re.search(r"W = ([-0-9.e+]+) kg", line).group(1))
    spread = float(re.search(r"spread ([-0-9.e+]+) %", line).group(1)) / 100
    meshCounts = foamCase.read_parameters(os.path.join(case, "constant", "meshCounts"))
    profile, Wfaces = euler_orifice_profile(case, D, width, t1)
    if abs(Wfaces / W - 1) > 0.01:
        raise RuntimeError(f"{case}: the mean orifice flux {Wfaces:.4g} kg/(m s) is not checkFlowRate's W {W:.4g}")
    across = int(meshCounts["nOrifice"]) * 2 ** refinement
    size = foamCase.read_parameters(os.path.join(case, "constant", "caseParameters")).get("orificeRefinementSize")
    summary = dict(D=D, width=width, dx=dx, headroom=headroom or 0.2, refinement=refinement,
                   refinementSize=size if refinement else None, cellsAcrossOrifice=across,
                   orificeCell=D / across, **steps, W=W, spread=spread,
                   demW=demW, cpu=cpu, timeStep=time_step_record(*solver_logs(case)),
                   profile=profile)
    summary["surface"] = bed_surface(case)
    summary["series"] = discharge_series(case)
    summary["quarters"] = [window_mean(summary["series"], t0 + i * (t1 - t0) / 4, t0 + (i + 1) * (t1 - t0) / 4)
                           for i in range(4)]
    write_json(os.path.join(case, "summary.json"), summary)
    keep = {"alpha.particles", "U.particles", "ps.particles", "C", "uniform"}
    for t, path in foamCase.time_directories(case):  # keep the case small: of each write what shows the flow
        if 0 < t and abs(t - t1) > 1e-9:
            for f in os.listdir(path):
                if f not in keep:
                    os.remove(os.path.join(path, f))
    return summary


def discharge_series(case, every=1e-3):
    """W(t) [kg/(m s)] of the outflow function object, averaged over bins of `every` seconds."""
    params = foamCase.read_parameters(os.path.join(case, "constant", "caseParameters"))
    t, m = foamCase.function_object_series(case, "outflow")
    bins = {}
    for (ta, _), (tb, mb) in zip(zip(t, m), zip(t[1:], m[1:])):
        b = int(tb / every)
        w, x = bins.get(b, (0.0, 0.0))
        bins[b] = (w + (tb - ta), x + (tb - ta) * mb / params["dx"])
    return [((b + 0.5) * every, x / w) for b, (w, x) in sorted(bins.items()) if w > 0]


def window_mean(series, a, b):
    values = [W for t, W in series if a <= t <= b]
    return sum(values) / len(values)


# Cells are grouped into columns by their centre's x rounded to 1 um: blockMesh's centres of one
# column differ in their last written digits where the cells are not a whole fraction of a millimetre.
def bed_surface(case):
    """The height [d] of the bed's free surface at each write: per column of cells the highest
    centre with alpha above half the initial alpha0, averaged over the columns."""
    params = foamCase.read_parameters(os.path.join(case, "constant", "caseParameters"))
    times = foamCase.time_directories(case)
    centres = foamCase.read_internal_field(os.path.join([p for t, p in times if os.path.exists(os.path.join(p, "C"))][0], "C"))
    record = []
    for t, path in times:
        alpha = foamCase.read_internal_field(os.path.join(path, "alpha.particles"), len(centres))
        top = {}
        for (x, y, _), a in zip(centres, alpha):
            if y > 0 and a > 0.5 * params["alpha0"]:
                top[round(x, 6)] = max(top.get(round(x, 6), 0.0), y)
        record.append(dict(t=t, height=sum(top.values()) / len(top) / D_SI if top else 0.0))
    return record


def solver_logs(case):
    """The logs of the tutorial's runSolver: the start's, then the discharge's."""
    return [os.path.join(case, "log.twoPhaseEulerFoam.startUp"), os.path.join(case, "log.twoPhaseEulerFoam")]


def solver_failure(*logs):
    """Where and why a solver stopped: the last time it reached and its FATAL ERROR's message (of
    the last of the logs that exists)."""
    text = open([log for log in logs if os.path.exists(log)][-1]).read()
    times = re.findall(r"^Time = (\S+)", text, flags=re.M)
    m = re.search(r"FOAM FATAL ERROR[ :]*\n(.*?)\n\n", text, flags=re.S)
    return dict(error=" ".join(m.group(1).split()) if m else "no FATAL ERROR in the log",
                failedAt=float(times[-1]) if times else 0.0)


def tutorial_steps():
    """The tutorial's steps: {maxCo (the discharge's), startUpMaxCo, startUpTime [s]}."""
    control = foamCase.read_parameters(os.path.join(EULER_TUTORIAL, "system", "controlDict"))
    p = foamCase.read_parameters(os.path.join(EULER_TUTORIAL, "constant", "caseParameters"))
    return dict(maxCo=control["maxCo"], startUpMaxCo=p["startUpMaxCo"], startUpTime=p["startUpTime"])


def tutorial_parameter(name):
    """An entry of the tutorial's constant/caseParameters."""
    return foamCase.read_parameters(os.path.join(EULER_TUTORIAL, "constant", "caseParameters"))[name]


def read_label_list(text, key):
    """A `key List<label|bool> N(...)` or `N{v}` entry of a mesh file, as a list of ints."""
    m = re.search(key + r"\s+List<\w+>\s*(\d+)\s*(\(([^)]*)\)|\{(\d+)\})", text) or \
        re.search(key + r"\s+(\d+)\s*(\(([^)]*)\)|\{(\d+)\})", text)
    if m.group(3) is not None:
        return [int(v) for v in m.group(3).split()]
    return [int(m.group(4))] * int(m.group(1))


def read_owner(path):
    text = open(path).read()
    body = text[text.index("FoamFile"):]
    m = re.search(r"\n(\d+)\s*\(", body[body.index("}"):])
    count = int(m.group(1))
    start = body.index("}") + m.end()
    return [int(v) for v in body[start:].split(None, count)[:count]]


def euler_orifice_profile(case, D, width, t1):
    """Across the orifice, per column of cells: the window-averaged alpha of the two cell rows
    beside the orifice plane and the window-averaged mass flux through the orifice face, as
    phi and v_z = -flux/(rhoS phi A) (m/s); and the W those fluxes sum to [kg/(m s)]."""
    mesh = os.path.join(case, "constant", "polyMesh")
    zones = open(os.path.join(mesh, "faceZones")).read()
    block = zones[zones.index("orifice"):]
    block = block[:block.index("\n}")]
    faces, flips = read_label_list(block, "faceLabels"), read_label_list(block, "flipMap")
    owner = read_owner(os.path.join(mesh, "owner"))
    time = [p for t, p in foamCase.time_directories(case) if abs(t - t1) < 1e-9][0]
    centres = foamCase.read_internal_field(os.path.join(time, "C"))
    n = len(centres)
    alpha = foamCase.read_internal_field(os.path.join(time, "alpha.particlesMean"), n)
    flux = foamCase.read_internal_field(os.path.join(time, "alphaRhoPhi.particlesMean"))
    params = foamCase.read_parameters(os.path.join(case, "constant", "caseParameters"))
    cellSize = params["dx"]  # the slab's depth
    rowHeight = cellSize / 2 ** int(params.get("orificeRefinement", 0))  # of the cells beside the orifice
    rows = {}
    for i, (x, y, _) in enumerate(centres):
        if abs(abs(y) - 0.5 * rowHeight) < 0.25 * rowHeight and abs(x - 0.5 * params["width"]) < 0.5 * params["orifice"]:
            rows.setdefault(round(x, 6), []).append(alpha[i])
    profile, total = [], 0.0
    for f, flip in zip(faces, flips):
        x = round(centres[owner[f]][0], 6)
        down = flux[f] * (-1 if flip else 1)  # kg/s through the face, downwards
        total += down
        a = sum(rows[x]) / len(rows[x])
        area = (params["orifice"] / len(faces)) * cellSize
        profile.append(dict(x=(x - 0.5 * params["width"]) / D_SI, phi=a,
                            vz=-down / (RHO_S * a * area) if a > 1e-9 else 0.0))
    return sorted(profile, key=lambda r: r["x"]), total / cellSize


def whole(x):
    return abs(x - round(x)) < 1e-6


def mesh_for(D, width, args):
    """blockMesh needs whole cells across the orifice and beside it: the cell size is args.dx,
    halved until the orifice holds a whole number of cells, and the continuum is narrowed by one
    cell if the sides do not (the width barely matters: tutorials/silo/convergence.md)."""
    dx = args.dx
    while not whole(D / dx):
        dx /= 2
    if not whole((width - D) / 2 / dx):
        width -= dx
    return argparse.Namespace(**dict(vars(args), dx=dx)), width


def beverloo_fit(Ds, Ws, errors=None):
    """Least-squares 2-D Beverloo W = C' (D - k)^(3/2) in the DEM's units; returns C', k."""
    import numpy as np
    from scipy.optimize import curve_fit
    model = lambda D, C, k: C * np.clip(D - k, 1e-9, None) ** 1.5  # noqa: E731
    p, cov = curve_fit(model, np.array(Ds), np.array(Ws), p0=(1.0, 1.0),
                       sigma=None if errors is None else np.array(errors), absolute_sigma=errors is not None)
    return p, np.sqrt(np.diag(cov))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", choices=("interFoam", "eulerEuler", "both"), default="both",
                        help="the incompressible silo (tutorials/silo), the Euler-Euler one "
                             "(tutorials/twoPhaseEulerFoam/silo) or both")
    parser.add_argument("--orifices", type=float, nargs="+", metavar="D",
                        help="only these of the DEM's orifices (d); default all")
    parser.add_argument("--dem", default=os.path.join(root, "validation", "demSilo", "runs"),
                        help="folder of granularSilo JSON summaries")
    parser.add_argument("--coeffs", default=os.path.join(here, "..", "chute", "fit", "granularRheologyCoeffs"))
    parser.add_argument("--output", default=os.path.join(here, "output"), help="OpenFOAM cases (resumable)")
    parser.add_argument("--report-dir", default=here)
    parser.add_argument("--dx", type=float, default=1.0, help="cell size in d")
    parser.add_argument("--fall", type=float, default=20.0, help="fall region below the orifice, in d")
    parser.add_argument("--fill-ratio", type=float, default=3.0, help="continuum fill height / width")
    parser.add_argument("--nu-max", type=float, default=10.0)
    parser.add_argument("--window", type=float, nargs=2, default=(0.15, 0.35), help="averaging window [s]")
    parser.add_argument("--no-paper", action="store_true", help="interFoam: skip the paper's constants")
    parser.add_argument("--mesh-check", type=float, nargs="*", default=[], metavar="D",
                        help="interFoam: also run these orifices (d) with cells of dx/2 (our fit)")
    parser.add_argument("--ee-mesh-check", type=float, nargs="*", default=None, metavar="D",
                        help="Euler-Euler: also run these orifices (d) with cells of dx/2; default: 6 and 16; 0: none")
    parser.add_argument("--ee-fine-dx", type=float, default=0.6667, metavar="DX",
                        help="Euler-Euler: also run every orifice with cells of DX d, in (dx/2, dx): W(D) and Beverloo "
                             "on a finer mesh, and with dx and dx/2 three meshes at the --ee-mesh-check orifices "
                             "(observed order, extrapolation); default 0.6667; 0: none")
    parser.add_argument("--ee-refinement-check", type=float, nargs=3, action="append", metavar=("D", "LEVELS", "SIZE"),
                        help="Euler-Euler: also run orifice D (d) with the cells in a box around the orifice halved "
                             "LEVELS times (1-3), the box SIZE orifice widths beside and below it and 1 + SIZE above "
                             "(the tutorial's orificeRefinement and orificeRefinementSize, [0, 10]); repeatable; "
                             "default: one halving at 6 d in boxes of 0.5 and 2, at 16 d of 0.5; D = 0: none")
    parser.add_argument("--ee-headroom-check", type=float, nargs=2, default=None, metavar=("D", "HEADROOM"),
                        help="Euler-Euler: also run orifice D (d) with the silo this many widths higher than its "
                             "fill (the tutorial's: 0.2)")
    parser.add_argument("--ee-max-co", type=float, default=None,
                        help="Euler-Euler: the discharge's maxCo of the runs against the DEM (default: the "
                             "tutorial's, 0.2; its start, until startUpTime, at the tutorial's startUpMaxCo)")
    parser.add_argument("--time-step-check", type=float, nargs=2, action="append", metavar=("D", "MAXCO"),
                        help="Euler-Euler: also run orifice D (d) with the discharge at this maxCo (the start as "
                             "the tutorial's); repeatable; default: D = 12 at 0.1; D = 0: none")
    parser.add_argument("--fine-start-up-check", type=float, nargs=2, action="append", metavar=("D", "MAXCO"),
                        help="Euler-Euler: --start-up-check on cells of --ee-fine-dx; repeatable; default: D = 6 at "
                             "0.0125; D = 0: none")
    parser.add_argument("--start-up-time-check", type=float, nargs=2, action="append", metavar=("D", "TIME"),
                        help="Euler-Euler: also run orifice D (d) with the start (at the tutorial's start maxCo) "
                             "until TIME s; repeatable; default: D = 6 until 0.25 s; D = 0: none")
    parser.add_argument("--start-up-check", type=float, nargs=2, action="append", metavar=("D", "MAXCO"),
                        help="Euler-Euler: also run orifice D (d) with the start at this maxCo (the discharge as "
                             "the tutorial's); repeatable; default: D = 6, 12 and 16 at 0.0125; D = 0: none")
    args = parser.parse_args()
    args.ee_max_co = tutorial_steps()["maxCo"] if args.ee_max_co is None else args.ee_max_co
    for name, values in (("--ee-max-co", [args.ee_max_co]),
                         ("--time-step-check", [m for D, m in args.time_step_check or [] if D]),
                         ("--start-up-check", [m for D, m in args.start_up_check or [] if D]),
                         ("--fine-start-up-check", [m for D, m in args.fine_start_up_check or [] if D])):
        for m in values:
            if not 0 < m <= 1:
                sys.exit(f"silo: {name} maxCo {m:g}: the allowed range is (0, 1]")
    if args.ee_fine_dx and not args.dx / 2 < args.ee_fine_dx < args.dx:
        sys.exit(f"silo: --ee-fine-dx {args.ee_fine_dx:g}: the allowed range is ({args.dx / 2:g}, {args.dx:g}) d "
                 "(0: none)")
    for D, levels, size in [c for c in args.ee_refinement_check or [] if c[0]]:  # D = 0: none
        if levels not in (1, 2, 3):
            sys.exit(f"silo: --ee-refinement-check {D:g} {levels:g} {size:g}: LEVELS must be 1, 2 or 3")
        if not 0 <= size <= 10:
            sys.exit(f"silo: --ee-refinement-check {D:g} {levels:g} {size:g}: the allowed range of SIZE is [0, 10]")
    env = openfoam_environment(root)
    dem = dem_runs(args.dem)
    if not dem:
        sys.exit(f"silo: no granularSilo summaries in {args.dem}; run validation/demSilo/run first")
    if args.orifices:
        unknown = [D for D in args.orifices if D not in dem]
        if unknown:
            sys.exit(f"silo: --orifices {unknown}: no DEM silo at these; the DEM's orifices are {sorted(dem)}")
        dem = {D: s for D, s in dem.items() if D in args.orifices}
    interFoam, eulerEuler = args.model in ("interFoam", "both"), args.model in ("eulerEuler", "both")
    # the time step: the discharge's at half the tutorial's at a middle orifice; the start's at half the
    # tutorial's at the smallest, that one and the largest, and a longer start at the smallest (results.md)
    args.time_step_check = [tuple(c) for c in (args.time_step_check or
                                               [(D, 0.1) for D in (12.0,) if D in dem]) if c[0]]
    args.fine_start_up_check = [tuple(c) for c in (args.fine_start_up_check or
                                                   [(D, 0.0125) for D in (6.0,) if D in dem]) if c[0]] \
        if args.ee_fine_dx else []
    args.start_up_check = [tuple(c) for c in (args.start_up_check or
                                              [(D, 0.0125) for D in (6.0, 12.0, 16.0) if D in dem]) if c[0]]
    args.ee_mesh_check = [D for D in (args.ee_mesh_check if args.ee_mesh_check is not None else
                                      [D for D in (6.0, 16.0) if D in dem]) if D]
    args.ee_refinement_check = [tuple(c) for c in (args.ee_refinement_check or
                                                   [c for c in ((6.0, 1, 0.5), (6.0, 1, 2.0), (16.0, 1, 0.5))
                                                    if c[0] in dem]) if c[0]]
    args.start_up_time_check = [tuple(c) for c in (args.start_up_time_check or
                                                   [(D, 0.25) for D in (6.0,) if D in dem]) if c[0]]
    for D, t in args.start_up_time_check:
        if not 0 < t < args.window[1]:
            sys.exit(f"silo: --start-up-time-check {D:g} {t:g}: the allowed range is (0, {args.window[1]:g}) s")
    variants = [args.coeffs] + ([] if args.no_paper else [None])
    for D in args.mesh_check + args.ee_mesh_check + \
            [D for D, _ in args.time_step_check + args.start_up_check + args.fine_start_up_check +
             args.start_up_time_check +
             [c[:2] for c in args.ee_refinement_check]] + \
            ([args.ee_headroom_check[0]] if args.ee_headroom_check else []):
        if D not in dem:
            sys.exit(f"silo: check at D = {D:g} d: no DEM silo there (orifices {sorted(dem)})")
    # (name, CPU estimate s, function returning the summary)
    steps = []
    results, meshCheck, eeChecks = {}, {}, {}

    def demW(D):
        return dem[D]["results"]["W"]["mean"] * RATE_UNIT  # kg/(m s) at d = 1 mm

    for D, s in sorted(dem.items()):
        width = float(s["input"]["width"])
        caseArgs, narrowed = mesh_for(D, width, args)
        rhoBulk = RHO_S * float(s["results"]["phi_bulk"])
        if interFoam:
            for c in variants:
                steps.append((f"interFoam D = {D:g} d, {'fit' if c else 'paper'}", 30 if caseArgs.dx == args.dx else 250,
                              (results, (D, "fit" if c else "paper")),
                              lambda D=D, w=narrowed, r=rhoBulk, c=c, a=caseArgs:
                              continuum_silo(args.output, D, w, r, c, a, env)))
        if eulerEuler:
            steps.append((f"Euler-Euler D = {D:g} d", 250, (results, (D, "ee")),
                          lambda D=D, w=width: euler_silo(args.output, D, w, demW(D), args, env, maxCo=args.ee_max_co)))
            if args.ee_fine_dx:
                steps.append((f"Euler-Euler D = {D:g} d at {args.ee_fine_dx:g} d", 1300,
                              (eeChecks, ("dx", D, args.ee_fine_dx)),
                              lambda D=D, w=width: euler_silo(args.output, D, w, demW(D), args, env,
                                                              maxCo=args.ee_max_co, dx=args.ee_fine_dx)))
    if interFoam:
        for D in args.mesh_check:
            coarse, width = mesh_for(D, float(dem[D]["input"]["width"]), args)
            fine = argparse.Namespace(**dict(vars(coarse), dx=coarse.dx / 2))
            steps.append((f"interFoam mesh check D = {D:g} d at {fine.dx:g} d", 500, (meshCheck, D),
                          lambda D=D, w=width, f=fine: continuum_silo(
                              args.output, D, w, RHO_S * float(dem[D]["results"]["phi_bulk"]), args.coeffs, f, env)))
    if eulerEuler:
        for D, maxCo in args.time_step_check:
            steps.append((f"Euler-Euler time-step check D = {D:g} d at maxCo {maxCo:g}", 500, (eeChecks, ("maxCo", D, maxCo)),
                          lambda D=D, m=maxCo: euler_silo(args.output, D, float(dem[D]["input"]["width"]), demW(D),
                                                          args, env, maxCo=m)))
        for D, maxCo in args.start_up_check:
            steps.append((f"Euler-Euler start-up check D = {D:g} d at maxCo {maxCo:g}", 500,
                          (eeChecks, ("startUpMaxCo", D, maxCo)),
                          lambda D=D, m=maxCo: euler_silo(args.output, D, float(dem[D]["input"]["width"]), demW(D),
                                                          args, env, maxCo=args.ee_max_co, startUpMaxCo=m)))
        for D, maxCo in args.fine_start_up_check:
            steps.append((f"Euler-Euler start-up check D = {D:g} d at maxCo {maxCo:g}, cells {args.ee_fine_dx:g} d",
                          2000, (eeChecks, ("startUpMaxCo", D, maxCo, args.ee_fine_dx)),
                          lambda D=D, m=maxCo: euler_silo(args.output, D, float(dem[D]["input"]["width"]), demW(D),
                                                          args, env, maxCo=args.ee_max_co, startUpMaxCo=m,
                                                          dx=args.ee_fine_dx)))
        for D, t in args.start_up_time_check:
            steps.append((f"Euler-Euler start-up time check D = {D:g} d until {t:g} s", 900,
                          (eeChecks, ("startUpTime", D, t)),
                          lambda D=D, t=t: euler_silo(args.output, D, float(dem[D]["input"]["width"]), demW(D),
                                                      args, env, maxCo=args.ee_max_co, startUpTime=t)))
        if args.ee_headroom_check:
            D, headroom = args.ee_headroom_check
            steps.append((f"Euler-Euler headroom check D = {D:g} d, {headroom:g} widths", 300,
                          (eeChecks, ("headroom", D)),
                          lambda D=D, h=headroom: euler_silo(args.output, D, float(dem[D]["input"]["width"]), demW(D),
                                                             args, env, headroom=h)))
        for D, levels, size in args.ee_refinement_check:
            steps.append((f"Euler-Euler refinement check D = {D:g} d, orifice cells halved {levels:g} times in a box "
                          f"of {size:g} D", 1000 * 4 ** (levels - 1), (eeChecks, ("refinement", D, int(levels), size)),
                          lambda D=D, n=int(levels), b=size: euler_silo(args.output, D, float(dem[D]["input"]["width"]),
                                                                        demW(D), args, env, refinement=n,
                                                                        refinementSize=b)))
        for D in args.ee_mesh_check:
            steps.append((f"Euler-Euler mesh check D = {D:g} d at {args.dx / 2:g} d", 4000, (eeChecks, ("dx", D, args.dx / 2)),
                          lambda D=D: euler_silo(args.output, D, float(dem[D]["input"]["width"]), demW(D), args,
                                                 env, dx=args.dx / 2)))
    progress = Progress([(name, estimate) for name, estimate, _, _ in steps])
    for name, _, (target, key), function in steps:
        progress.begin(name)
        before = time.time()
        try:
            target[key] = function()
        except RuntimeError as e:  # a solver that failed: reported, and kept (failed.json) so that a rerun skips it
            print(f"silo: {name}: {e}", file=sys.stderr)
            target[key] = dict(error=str(e))
        progress.end(skipped=time.time() - before < 2)  # resumed from its summary
    write_report(args, dem, results, meshCheck, eeChecks)


def write_report(args, dem, results, meshCheck, eeChecks):
    velocity = math.sqrt(G * D_SI)
    Ds = sorted(dem)
    Wdem = [dem[D]["results"]["W"]["mean"] for D in Ds]
    Wse = [dem[D]["results"]["W"]["stderr"] for D in Ds]
    rho = {D: dem[D]["results"]["rho_bulk"] for D in Ds}  # m d^-3, as the continuum's rhoBulk / (m d^-3)

    def continuum_W(D, c):
        r = results.get((D, c))
        return None if r is None or "error" in r else r["W"] / RATE_UNIT

    widths = " and ".join(sorted({"%g" % float(dem[D]["input"]["width"]) for D in Ds}, key=float))
    lines = ["# DEM to continuum: the silo", "",
             f"Written by `validation/demToContinuum/silo/run` on {platform_line()}; every OpenFOAM run one "
             "process at nice 10 (CPU: its own; when and beside what the runs ran: README.md).", "",
             "DEM: `validation/demSilo` (granularSilo: quasi-2-D slab 4 d deep, periodic in depth, rough frozen "
             f"walls {widths} d apart and a rough frozen floor with a slot orifice of clear width D, fill 50 d kept by "
             "re-insertion; Silbert contact K = 2e5, e = 0.883, mu = 0.5; W from the re-insertion count, block "
             "errors).", "", "## interFoam (incompressible)", "", "`tutorials/silo` (interFoam, the model with `regularisation wellPosed`, "
             f"nuMax {args.nu_max:g} m2/s, predictor off) at d = 1 mm, rhoS = 2500 kg/m3, k = K m g/d = "
             f"{K_SI:.4g} N/m, the DEM's bulk density, the same width and orifice in d (narrowed by one cell where "
             f"blockMesh needs whole cells beside the orifice), cells {args.dx:g} d (halved where the orifice would not "
             f"hold whole cells; table below), an open fall region "
             f"{args.fall:g} d deep, filled {args.fill_ratio:g} widths high (it cannot refill); W averaged over "
             f"{args.window[0]:g}-{args.window[1]:g} s. Constants: `our fit` = the chute chain's fit from simple "
             "shear at the same contact law (`validation/demToContinuum/chute/fit/granularRheologyCoeffs`); "
             "`paper` = Table II at mu = 0.5.", "",
             "W in m g^1/2 d^-3/2 (per unit depth; 1 unit = %.4g kg/(m s) at d = 1 mm); Beverloo number "
             "B = W/(rho_b sqrt(g) D^1.5)." % RATE_UNIT, "",
             "| D [d] | DEM W | DEM B | interFoam cells [d] | interFoam W, our fit | error | interFoam W, paper | "
             "error | DEM CPU s | interFoam CPU s (fit, paper) |", "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for D, W, se in zip(Ds, Wdem, Wse):
        cells = []
        for c in ("fit", "paper"):
            Wc = continuum_W(D, c)
            cells += ["—", "—"] if Wc is None else [f"{Wc:.2f}", f"{100 * (Wc / W - 1):+.1f} %"]
        cpu = ", ".join(f"{results[(D, c)]['cpu']:.0f}" for c in ("fit", "paper") if (D, c) in results)
        dxCase = results[(D, "fit")]["dx"] if (D, "fit") in results else float("nan")
        lines.append(f"| {D:g} | {W:.2f} ± {se:.2f} | {W / (rho[D] * D ** 1.5):.3f} | {dxCase:g} | {cells[0]} | {cells[1]} | "
                     f"{cells[2]} | {cells[3]} | {dem[D]['metadata']['cpu_time_s']:.0f} | {cpu} |")
    lines += ["", "Goal of the incompressible study: W within 10 % of the DEM for every D >= 10 d."]
    big = [(D, continuum_W(D, "fit") / W - 1) for D, W in zip(Ds, Wdem) if D >= 10 and continuum_W(D, "fit")]
    if big:
        worst = max(big, key=lambda x: abs(x[1]))
        lines.append(f"Our fit: largest error at D >= 10 d {100 * worst[1]:+.1f} % (D = {worst[0]:g} d): "
                     f"{'met' if abs(worst[1]) <= 0.10 else 'NOT met'}.")

    lines += euler_table(args, dem, results)

    # Beverloo fits W = C rho_b sqrt(g) (D - k)^(3/2), rho_b the DEM's (mean over the orifices).
    rhoMean = sum(rho.values()) / len(rho)
    lines += ["", "## Beverloo fit", "",
              "W = C rho_b sqrt(g) (D - k d)^(3/2), least squares (DEM: weighted by its block errors), "
              f"rho_b = {rhoMean:.4f} m d^-3 (the DEM's phi_bulk {rhoMean * math.pi / 6:.4f}):", "",
              "| model | C | k | orifices |", "|---|---:|---:|---|"]
    fits = {}
    if len(Ds) >= 3:
        (Cp, k), (Cse, kse) = beverloo_fit(Ds, Wdem, Wse)
        fits["DEM"] = (Cp, k)
        beverlooDEM = (Cse / rhoMean, kse)
        lines.append(f"| DEM | {Cp / rhoMean:.3f} ± {Cse / rhoMean:.3f} | {k:.2f} ± {kse:.2f} | "
                     f"{', '.join(f'{D:g}' for D in Ds)} |")
        for c in ("fit", "paper"):
            sel = [(D, continuum_W(D, c)) for D in Ds if continuum_W(D, c)]
            if len(sel) >= 3:
                (Cp, k), (Cse, kse) = beverloo_fit([x for x, _ in sel], [w for _, w in sel])
                fits[c] = (Cp, k)
                lines.append(f"| interFoam, {'our fit' if c == 'fit' else 'paper'} | {Cp / rhoMean:.3f} ± "
                             f"{Cse / rhoMean:.3f} | {k:.2f} ± {kse:.2f} | {', '.join(f'{D:g}' for D, _ in sel)} |")
        goals = []
        for name, sel in ((f"Euler-Euler, cells {args.dx:.3g} d", [(D, continuum_W(D, "ee")) for D in Ds
                                                                   if continuum_W(D, "ee")]),
                          (f"Euler-Euler, cells {args.ee_fine_dx:.3g} d", fine_W(args, eeChecks))):
            if len(sel) >= 3:
                fits[name], row, goal = euler_beverloo(name, sel, rhoMean, fits["DEM"], beverlooDEM)
                lines.append(row)
                goals.append(f"{name}: {goal}")
        if goals:
            lines += ["", "Goal: the Euler-Euler C and k within twice the DEM's error bars. " + "; ".join(goals) + "."]

    if meshCheck:
        lines += ["", "## interFoam: mesh", "", "| D [d] | cells [d] | interFoam W, our fit | change against the tutorial-style mesh |",
                  "|---:|---:|---:|---:|"]
        for D, fine in meshCheck.items():
            coarse = continuum_W(D, "fit")
            lines.append(f"| {D:g} | {fine['dx']:g} | {fine['W'] / RATE_UNIT:.2f} | "
                         f"{100 * (fine['W'] / RATE_UNIT / coarse - 1):+.1f} % |" if coarse else "")

    # Orifice: the DEM's phi and v_z across the slot against the continuum's.
    lines += ["", "## Across the orifice, interFoam", "",
              "Mean over the slot |x| < D/2 of the solid fraction and of the vertical velocity (sqrt(g d)); DEM: "
              "1 d bins in the slab |z| < 1 d around the orifice plane; interFoam: the two cell rows beside it.", "",
              "phi interFoam = the bulk phi the incompressible solver carries (alpha phi_bulk); phi law = the model's "
              "own solid fraction at the local p and gammaDot (`writeFields on`, the inverse pressure law), which the "
              "solver does not use; W law = rho_s sum phi_law v_z dx over the slot, the rate the continuum's velocity "
              "would carry with that solid fraction (a diagnostic, not a solution).", "",
              "| D [d] | phi DEM | phi interFoam | phi law | v_z DEM | v_z interFoam (our fit) | W DEM | W law | error |",
              "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for D in Ds:
        prof = [r for r in dem[D]["profile"] if abs(r["x"]) < D / 2]
        phiD = sum(r["phi"] for r in prof) / len(prof)
        vzD = sum(r["vz"] for r in prof) / len(prof)
        r = results.get((D, "fit"))
        if r:
            phiC = sum(q["alpha"] for q in r["profile"]) / len(r["profile"]) * dem[D]["results"]["phi_bulk"]
            vzC = sum(q["vz"] for q in r["profile"]) / len(r["profile"]) / velocity
            phiL = sum(q["phiLaw"] for q in r["profile"]) / len(r["profile"])
            dx = r["dx"]
            Wlaw = -sum(q["massFluxLaw"] for q in r["profile"]) / velocity * dx * (6 / math.pi)  # m/(d sqrt(d/g))
            Wd = dem[D]["results"]["W"]["mean"]
            lines.append(f"| {D:g} | {phiD:.3f} | {phiC:.3f} | {phiL:.3f} | {vzD:.2f} | {vzC:.2f} | {Wd:.2f} | "
                         f"{Wlaw:.2f} | {100 * (Wlaw / Wd - 1):+.1f} % |")
    lines += euler_orifice_table(dem, results)
    lines += euler_fine_mesh(args, dem, results, eeChecks)
    lines += euler_checks(args, results, eeChecks)
    lines += mesh_convergence(args, results, eeChecks)
    with open(os.path.join(args.report_dir, "results.md.tmp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(os.path.join(args.report_dir, "results.md.tmp"), os.path.join(args.report_dir, "results.md"))
    print("\n".join(lines))
    plots(args, dem, results, fits, rhoMean, velocity, eeChecks)


def euler_beverloo(name, sel, rhoMean, demFit, demErrors):
    """The Beverloo fit of an Euler-Euler set [(D, W)], its table row and the goal's verdict against the
    DEM's fit (C', k) and its 1-sigma errors (C, k)."""
    (Cp, k), (Cse, kse) = beverloo_fit([D for D, _ in sel], [w for _, w in sel])
    C, CD, kD = Cp / rhoMean, demFit[0] / rhoMean, demFit[1]
    CseD, kseD = demErrors
    row = f"| {name} | {C:.3f} ± {Cse / rhoMean:.3f} | {k:.2f} ± {kse:.2f} | {', '.join(f'{D:g}' for D, _ in sel)} |"
    goal = (f"C {C:.3f} against {CD:.3f} ± {2 * CseD:.3f}: {'met' if abs(C - CD) <= 2 * CseD else 'NOT met'}, "
            f"k {k:.2f} against {kD:.2f} ± {2 * kseD:.2f}: {'met' if abs(k - kD) <= 2 * kseD else 'NOT met'}")
    return (Cp, k), row, goal


def fine_W(args, eeChecks):
    """[(D, W in the DEM's units)] of the runs on cells of --ee-fine-dx that did not fail."""
    return [(key[1], r["W"] / RATE_UNIT) for key, r in sorted(eeChecks.items())
            if is_fine(args, key) and "error" not in r]


def is_fine(args, key):
    """Whether an Euler-Euler check is of the sweep on cells of --ee-fine-dx."""
    kind, D, *rest = key
    return kind == "dx" and bool(args.ee_fine_dx) and abs(rest[0] - args.ee_fine_dx) < 1e-12


def euler_fine_mesh(args, dem, results, eeChecks):
    """Every orifice on cells of --ee-fine-dx against the DEM and against the runs on cells of dx."""
    runs = {k[1]: r for k, r in eeChecks.items() if is_fine(args, k)}
    if not runs:
        return []
    lines = ["", f"## Euler-Euler on cells of {args.ee_fine_dx:.3g} d", "",
             f"The runs above on cells of about {args.ee_fine_dx:.3g} d (setMeshCounts: whole cells across the "
             "orifice and beside it), the steps and the window as above.", "",
             "| D [d] | orifice cells (size [d]) | DEM W | Euler-Euler W | error | goal | the window's quarters | "
             f"W on cells of {args.dx:g} d | change | CPU s | steps |", "|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|"]
    verdicts = []
    for D, r in sorted(runs.items()):
        base = results.get((D, "ee"))
        ok, cells = euler_W_cells(D, r, dem)
        verdicts.append(ok)
        coarse = ["—", "—"] if base is None or "error" in base or "error" in r else \
            [f"{base['W'] / RATE_UNIT:.2f}", f"{100 * (r['W'] / base['W'] - 1):+.1f} %"]
        lines.append(f"| {D:g} | {cells} | {coarse[0]} | {coarse[1]} | {r['cpu']:.0f} | {r['timeStep']['steps']} |")
    return lines + euler_goal_line(verdicts, f" on cells of {args.ee_fine_dx:.3g} d")


def observed_order(h, W):
    """The order p of W(h) = W_inf + a h^p through three meshes h1 > h2 > h3 (any ratios), by bisection
    of (W1 - W2) / (W2 - W3) = (h1^p - h2^p) / (h2^p - h3^p) in p in (0.05, 8); None where the changes are
    not monotone or the ratio is outside that range."""
    (h1, h2, h3), (W1, W2, W3) = h, W
    if (W1 - W2) * (W2 - W3) <= 0:
        return None
    target = (W1 - W2) / (W2 - W3)
    ratio = lambda p: (h1 ** p - h2 ** p) / (h2 ** p - h3 ** p)  # noqa: E731, increasing in p
    lo, hi = 0.05, 8.0
    if not ratio(lo) < target < ratio(hi):
        return None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ratio(mid) < target else (lo, mid)
    return 0.5 * (lo + hi)


def mesh_convergence(args, results, eeChecks):
    """At the orifices run on three or more meshes: the observed order and the extrapolation to h -> 0."""
    rows = []
    for D in sorted({k[1] for k in eeChecks if k[0] == "dx"}):
        runs = [results.get((D, "ee"))] + [r for k, r in eeChecks.items() if k[0] == "dx" and k[1] == D]
        runs = sorted((r for r in runs if r and "error" not in r), key=lambda r: -r["orificeCell"])
        if len(runs) < 3:
            continue
        runs = runs[-3:]  # the three finest
        h, W = [r["orificeCell"] for r in runs], [r["W"] for r in runs]
        p = observed_order(h, W)
        Winf = None if p is None else W[2] + (W[2] - W[1]) / ((h[1] / h[2]) ** p - 1)
        first = W[2] + (W[2] - W[1]) * h[2] / (h[1] - h[2])  # the two finest at order 1
        gci = 1.25 * abs(W[2] - W[1]) / (W[2] * (h[1] / h[2] - 1))
        rows.append((D, runs, p, Winf, first, gci))
    if not rows:
        return []
    lines = ["", "**Convergence in the mesh.** W on three uniform meshes (cells of about h d; h the size across "
             "the orifice); p the observed order of W(h) = W_inf + a h^p through the three (bisection), W_inf its "
             "extrapolation to h -> 0 from the two finest at that order (Richardson); W_1 the same at order 1 "
             "(the formal order: Euler in time at a step set by the Courant number, so proportional to h, and TVD "
             "limiters, first order where they act) and GCI_1 the fine mesh's grid convergence index "
             "at order 1, 1.25 |W3 - W2| / (W3 (h2/h3 - 1)) (Roache's band of the mesh error, the conservative "
             "one where the observed order is far from the formal). Errors: against the DEM.", "",
             "| D [d] | W at h (error) | change between the two finest | observed order p | W_inf | W_inf error | "
             "W_1 | W_1 error | GCI_1 |", "|---:|---|---:|---:|---:|---:|---:|---:|---:|"]
    for D, runs, p, Winf, first, gci in rows:
        demW = runs[0]["demW"]
        cells = ", ".join(f"{r['orificeCell']:.3g}: {r['W']:.4g} ({100 * (r['W'] / demW - 1):+.1f} %)" for r in runs)
        order = "none (not monotone, or outside (0.05, 8))" if p is None else f"{p:.2f}"
        extrapolation = "— | —" if p is None else f"{Winf:.4g} | {100 * (Winf / demW - 1):+.1f} %"
        lines.append(f"| {D:g} | {cells} | {100 * (runs[2]['W'] / runs[1]['W'] - 1):+.1f} % | {order} | {extrapolation} | {first:.4g} | "
                     f"{100 * (first / demW - 1):+.1f} % | {100 * gci:.1f} % |")
    return lines


def euler_goal(D):
    """The issue's goal for W: 10 % at D >= 10 d, 15 % below."""
    return 0.10 if D >= 10 else 0.15


def euler_table(args, dem, results):
    Ds = [D for D in sorted(dem) if (D, "ee") in results]
    if not Ds:
        return []
    tutorial = tutorial_steps()
    lines = ["", "## Euler-Euler (twoPhaseEulerFoam, the particle-phase stress model)", "",
             "`tutorials/twoPhaseEulerFoam/silo` at the DEM's orifice and width (d = 1 mm, k = K m g/d, the chute "
             "chain's fitted constants, filled 3 widths high, fall region 20 d), cells of about 1 d (setMeshCounts: "
             f"whole cells across the orifice and beside it), its runSolver: the start until "
             f"{tutorial['startUpTime']:g} s at maxCo {tutorial['startUpMaxCo']:g}, then the "
             f"discharge at maxCo {args.ee_max_co:g} (the tutorial's: {tutorial['maxCo']:g}; the table 'time step' "
             "below), W over the same window. "
             "The time step: the fraction of steps in which each Courant number was the largest (`Co`: the "
             "mixture flux, `Ur`: the phases' relative flux, 'Max Ur Courant Number'; twoPhaseEulerFoam sets "
             "the step from the larger).", "",
             "The window's quarters: the error of W averaged over each quarter of the window (the rate comes in "
             "bursts: `eulerEulerDischarge.png`).", "",
             "| D [d] | orifice cells (size [d]) | DEM W | Euler-Euler W | error | goal | the window's quarters | "
             "interFoam W (our fit) | error | CPU s | steps | mean dt [s] | step set by |",
             "|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---|"]
    verdicts = []
    for D in Ds:
        r = results[(D, "ee")]
        W = dem[D]["results"]["W"]["mean"]
        ok, cells = euler_W_cells(D, r, dem)
        verdicts.append(ok)
        i = results.get((D, "fit"))
        inter = ["—", "—"] if i is None or "error" in r else \
            [f"{i['W'] / RATE_UNIT:.2f}", f"{100 * (i['W'] / RATE_UNIT / W - 1):+.1f} %"]
        ts = r["timeStep"]
        lines.append(f"| {D:g} | {cells} | {inter[0]} | {inter[1]} | "
                     f"{r['cpu']:.0f} | {ts['steps']} | {ts['meanDeltaT']:.3g} | {binding_line(ts)} |")
    return lines + euler_goal_line(verdicts)


def euler_W_cells(D, r, dem):
    """The columns every Euler-Euler W table shares (orifice cells, DEM W, W, error, goal, the window's
    quarters) and whether the goal is met; a failed run's say so."""
    W, se = dem[D]["results"]["W"]["mean"], dem[D]["results"]["W"]["stderr"]
    if "error" in r:
        return False, f"— | {W:.2f} ± {se:.2f} | failed at t = {r['failedAt']:.4g} s: {r['error']} | — | NOT met | —"
    We = r["W"] / RATE_UNIT
    ok = abs(We / W - 1) <= euler_goal(D)
    quarters = " / ".join(f"{100 * (q / r['demW'] - 1):+.0f}" for q in r.get("quarters", []))
    return ok, (f"{r['cellsAcrossOrifice']} ({r['orificeCell']:.3f}) | {W:.2f} ± {se:.2f} | {We:.2f} | "
                f"{100 * (We / W - 1):+.1f} % | {100 * euler_goal(D):g} %: {'met' if ok else 'NOT met'} | {quarters} %")


def euler_goal_line(verdicts, cells=""):
    """The verdict of the goal on W over a table's orifices."""
    return ["", f"Goal (W within 10 % of the DEM at D >= 10 d, 15 % at 6-9 d){cells}: "
                f"{'met' if all(verdicts) else 'NOT met'} (met at {sum(verdicts)} of {len(verdicts)} orifices)."]


def slot_mean(profile, D, key):
    rows = [r for r in profile if abs(r["x"]) < D / 2]
    return sum(r[key] for r in rows) / len(rows)


def euler_orifice_table(dem, results):
    Ds = [D for D in sorted(dem) if (D, "ee") in results and "error" not in results[(D, "ee")]]
    if not Ds:
        return []
    velocity = math.sqrt(G * D_SI)
    lines = ["", "## Across the orifice, Euler-Euler", "",
             "Means over the slot |x| < D/2. DEM as above; Euler-Euler: the window's time averages (fieldAverage "
             "over every time step, 0.15-0.35 s) of alpha in the two cell rows beside the orifice plane, and "
             "v_z = mean mass flux through each orifice face / (rhoS phi): the mass-weighted velocity whose "
             "flux sums to W. Goal: phi within 0.03 of the DEM's.", "",
             "| D [d] | phi DEM | phi Euler-Euler | difference | goal | v_z DEM | v_z Euler-Euler | difference |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    verdicts = []
    for D in Ds:
        phiD, vzD = slot_mean(dem[D]["profile"], D, "phi"), slot_mean(dem[D]["profile"], D, "vz")
        prof = results[(D, "ee")]["profile"]
        phiE, vzE = slot_mean(prof, D, "phi"), slot_mean(prof, D, "vz") / velocity
        ok = abs(phiE - phiD) <= 0.03
        verdicts.append(ok)
        lines.append(f"| {D:g} | {phiD:.3f} | {phiE:.3f} | {phiE - phiD:+.3f} | {'met' if ok else 'NOT met'} | "
                     f"{vzD:.2f} | {vzE:.2f} | {100 * (vzE / vzD - 1):+.1f} % |")
    lines += ["", f"Goal (phi across the orifice within 0.03): {'met' if all(verdicts) else 'NOT met'} (met at "
              f"{sum(verdicts)} of {len(verdicts)} orifices)."]
    return lines


def euler_checks(args, results, eeChecks):
    """Each check against the run it varies: the run against the DEM on cells of dx, or on its own cells
    (a check on cells of --ee-fine-dx against that sweep's run); the sweep itself has its own table."""
    if not eeChecks:
        return []
    lines = ["", "## Euler-Euler: time step, mesh, headroom", "",
             "| D [d] | run | W [kg/(m s)] | error against the DEM | against | its W | change of W | CPU s (both) | "
             "steps (both) |", "|---:|---|---:|---:|---|---:|---:|---:|---:|"]
    def steps_label(x):
        cells = "" if abs(x["dx"] - args.dx) < 1e-12 else f"cells {x['dx']:.3g} d: "
        return cells + f"start to {x.get('startUpTime', 0):g} s at maxCo {x.get('startUpMaxCo', 0):g}, " \
            f"discharge {x['maxCo']:g}"

    labels = dict(maxCo=steps_label, startUpMaxCo=steps_label, startUpTime=steps_label,
                  dx=lambda x: f"cells {x['dx']:g} d" + (f", {x['cellsAcrossOrifice']} across the orifice"
                                                         if "cellsAcrossOrifice" in x else ""),
                  refinement=lambda x: f"cells {x['dx']:g} d, around the orifice {x['orificeCell']:.3g} d "
                                       f"({x['cellsAcrossOrifice']} across it" +
                                       (f"; box {x['refinementSize']:g} D" if x.get("refinementSize") else "") + ")",
                  headroom=lambda x: f"silo {x.get('headroom', 0.2):g} widths above the fill")

    def W(x):
        return f"failed at t = {x['failedAt']:.4g} s" if "error" in x else f"{x['W']:.4g}"

    for (kind, D, *rest), r in sorted(eeChecks.items()):
        if is_fine(args, (kind, D, *rest)):
            continue
        own = kind != "dx" and "error" not in r and abs(r["dx"] - args.dx) >= 1e-12
        base = eeChecks.get(("dx", D, r["dx"])) if own else results.get((D, "ee"))
        if base is None:
            continue
        error = "—" if "error" in r else f"{100 * (r['W'] / r['demW'] - 1):+.1f} %"
        change = "—" if "error" in r or "error" in base else f"{100 * (r['W'] / base['W'] - 1):+.1f} %"
        lines.append(f"| {D:g} | {labels[kind](r)} | {W(r)} | {error} | {labels[kind](base)} | {W(base)} | {change} | "
                     f"{r['cpu']:.0f}, {base['cpu']:.0f} | {r['timeStep']['steps']}, {base['timeStep']['steps']} |")
    return lines + time_step_convergence(results, eeChecks)


def time_step_series(results, eeChecks, key="startUpMaxCo"):
    """{(D, dx): [(step, summary)] by falling step}, the step the start's maxCo (key startUpMaxCo, the
    discharge's as the runs against the DEM) or the discharge's (key maxCo, the start's as theirs): the
    runs against the DEM and those of the mesh checks, and the checks of that kind on the same cells."""
    other = "maxCo" if key == "startUpMaxCo" else "startUpMaxCo"
    series = {}
    bases = [r for (D, kind), r in results.items() if kind == "ee"] + \
        [r for (kind, *_), r in eeChecks.items() if kind == "dx"]
    for r in bases:
        if "error" not in r and key in r:
            series.setdefault((r["D"], r["dx"]), {})[r[key]] = r
    for (kind, D, *rest), r in eeChecks.items():
        if kind == key and "error" not in r and (D, r["dx"]) in series and \
                abs(r.get(other, 0) - next(iter(series[(D, r["dx"])].values())).get(other, 0)) < 1e-12:
            series[(D, r["dx"])][r[key]] = r
    return {k: sorted(s.items(), reverse=True) for k, s in series.items() if len(s) >= 2}


def extrapolated(pair):
    """First-order extrapolation to maxCo -> 0 from two runs: W0 = W2 + (W2 - W1) m2 / (m1 - m2)."""
    (m1, r1), (m2, r2) = pair
    return r2["W"] + (r2["W"] - r1["W"]) * m2 / (m1 - m2)


def richardson(series):
    """The extrapolation to maxCo -> 0 from the two smallest maxCo and the observed order from the three
    smallest, if they halve."""
    (m1, r1), (m2, r2) = series[-2:]
    W0 = extrapolated(series[-2:])
    order = None
    if len(series) >= 3:
        (m0, r0) = series[-3]
        d1, d2 = r0["W"] - r1["W"], r1["W"] - r2["W"]
        if abs(m0 / m1 - 2) < 1e-9 and abs(m1 / m2 - 2) < 1e-9 and d1 * d2 > 0:
            order = math.log2(d1 / d2)
    return W0, order


def time_step_convergence(results, eeChecks):
    series = time_step_series(results, eeChecks)
    if not series:
        return []
    lines = ["", "**Convergence in the start's time step.** W at every start maxCo (until startUpTime; the "
             "discharge at the runs' maxCo; the rate's error against the DEM in brackets); W0 the first-order "
             "(Richardson) extrapolation to a start at maxCo -> 0 from the two smallest, "
             "W0 = W2 + (W2 - W1) m2 / (m1 - m2); p the observed order where three maxCo halve "
             "(log2 of the ratio of successive changes; 1 for a first-order error); where more than two runs "
             "exist, W0 also from the two largest. `timeStep.png`.", "",
             "| D [d] | cells [d] | W at the start's maxCo (error) | W0 | W0 error against the DEM | observed order p | "
             "W at the smallest maxCo over W0 | W0 from the two largest maxCo |", "|---:|---:|---|---:|---:|---:|---:|---:|"]
    verdicts = []
    for (D, dx), s in sorted(series.items()):
        W0, order = richardson(s)
        demW = s[0][1]["demW"]
        verdicts.append(abs(W0 / demW - 1) <= euler_goal(D))
        runs = ", ".join(f"{m:g}: {r['W']:.4g} ({100 * (r['W'] / demW - 1):+.1f} %)" for m, r in s)
        lines.append(f"| {D:g} | {dx:.3g} | {runs} | {W0:.4g} | {100 * (W0 / demW - 1):+.1f} % | "
                     f"{'—' if order is None else f'{order:.2f}'} | {100 * (s[-1][1]['W'] / W0 - 1):+.1f} % | "
                     f"{'—' if len(s) < 3 else f'{extrapolated(s[:2]):.4g}'} |")
    return lines + ["", f"The goal (10 % at D >= 10 d, 15 % below) at W0: met at {sum(verdicts)} of {len(verdicts)} "
                        f"orifices" + ("" if all(verdicts) else " (NOT met at " + ", ".join(
                            f"{D:g} d on cells of {dx:.3g} d" for ((D, dx), _), ok in zip(sorted(series.items()), verdicts)
                            if not ok) + ")") + "."]


def plots(args, dem, results, fits, rhoMean, velocity, eeChecks):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError:
        print("silo: matplotlib missing, no plots", file=sys.stderr)
        return
    Ds = sorted(dem)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.errorbar(Ds, [dem[D]["results"]["W"]["mean"] for D in Ds], [dem[D]["results"]["W"]["stderr"] for D in Ds],
                fmt="ko", label="DEM (granularSilo)")
    for c, style, label in (("fit", "s", "interFoam, our fit"), ("paper", "^", "interFoam, paper"),
                            ("ee", "D", f"Euler-Euler, cells {args.dx:.3g} d")):
        sel = [D for D in Ds if (D, c) in results and "error" not in results[(D, c)]]
        if sel:
            ax.plot(sel, [results[(D, c)]["W"] / RATE_UNIT for D in sel], style, mfc="none", label=label)
    fine = fine_W(args, eeChecks)
    if fine:
        ax.plot([D for D, _ in fine], [W for _, W in fine], "v", mfc="none",
                label=f"Euler-Euler, cells {args.ee_fine_dx:.3g} d")
    x = np.linspace(min(Ds) * 0.8, max(Ds) * 1.05, 100)
    for name, (Cp, k) in fits.items():
        ax.plot(x, Cp * np.clip(x - k, 0, None) ** 1.5, "-", lw=0.8,
                label=f"Beverloo {name}: C = {Cp / rhoMean:.2f}, k = {k:.2f}")
    ax.set_xlabel("D [d]")
    ax.set_ylabel("W [m g$^{1/2}$ d$^{-3/2}$]")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.report_dir, "W.png"), dpi=120)
    series = time_step_series(results, eeChecks)
    if series:
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(9, 4), sharey=True)
        colour = {D: f"C{i}" for i, D in enumerate(Ds)}  # one colour per orifice in both panels
        for (D, dx), s in sorted(series.items()):  # cells finer than dx dashed
            line, = ax.plot([m for m, _ in s], [r["W"] / r["demW"] for _, r in s], "o-" if dx == args.dx else "s--",
                            color=colour[D], label=f"D = {D:g} d" + ("" if dx == args.dx else f", cells {dx:.3g} d"))
            W0, _ = richardson(s)
            ax.plot([0, s[-1][0]], [W0 / s[-1][1]["demW"], s[-1][1]["W"] / s[-1][1]["demW"]], ":",
                    color=line.get_color())
        for (D, dx), s in sorted(time_step_series(results, eeChecks, "maxCo").items()):
            bx.plot([m for m, _ in s], [r["W"] / r["demW"] for _, r in s], "x-", color=colour[D], label=f"D = {D:g} d")
        for a, xlabel, title in ((ax, "maxCo of the start (until startUpTime)",
                                  "the start's step (dotted: to maxCo -> 0)"),
                                 (bx, "maxCo of the discharge", "the discharge's step")):
            steps = [x for line in a.get_lines() for x in line.get_xdata()]
            a.axhline(1, color="k", ls="--", lw=0.8, label="DEM")
            a.set_xlim(0, 1.1 * max(steps, default=1))
            a.set_xlabel(xlabel)
            a.set_title(title, fontsize=9)
            a.legend(fontsize=7)
        ax.set_ylabel("Euler-Euler W / DEM W")
        fig.tight_layout()
        fig.savefig(os.path.join(args.report_dir, "timeStep.png"), dpi=120)
    ee = [D for D in Ds if (D, "ee") in results and "series" in results[(D, "ee")]]
    if ee:
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for D in ee:
            r = results[(D, "ee")]
            ax.plot([t for t, _ in r["series"]], [W / r["demW"] for _, W in r["series"]], "-", lw=0.8,
                    label=f"D = {D:g} d")
        ax.axhline(1, color="k", ls="--", lw=0.8, label="DEM")
        ax.axvspan(*args.window, alpha=0.12, color="grey", label="averaging window")
        ax.set_ylim(0, 3)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("Euler-Euler W / DEM W")
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        fig.savefig(os.path.join(args.report_dir, "eulerEulerDischarge.png"), dpi=120)
    fig, axes = plt.subplots(2, len(Ds), figsize=(3 * len(Ds), 5), sharey="row", squeeze=False)
    for j, D in enumerate(Ds):
        prof = [r for r in dem[D]["profile"] if abs(r["x"]) < 1.5 * D / 2 + 2]
        axes[0][j].plot([r["x"] for r in prof], [-r["vz"] for r in prof], "k.-", label="DEM")
        axes[1][j].plot([r["x"] for r in prof], [r["phi"] for r in prof], "k.-", label="DEM")
        r = results.get((D, "fit"))
        if r:
            axes[0][j].plot([q["x"] for q in r["profile"]], [-q["vz"] / velocity for q in r["profile"]], "s-",
                            mfc="none", label="interFoam (our fit)")
            axes[1][j].plot([q["x"] for q in r["profile"]],
                            [q["alpha"] * dem[D]["results"]["phi_bulk"] for q in r["profile"]], "s-", mfc="none",
                            label="interFoam (our fit)")
        r = results.get((D, "ee"))
        if r and "error" not in r:
            axes[0][j].plot([q["x"] for q in r["profile"]], [-q["vz"] / velocity for q in r["profile"]], "D-",
                            mfc="none", label="Euler-Euler")
            axes[1][j].plot([q["x"] for q in r["profile"]], [q["phi"] for q in r["profile"]], "D-", mfc="none",
                            label="Euler-Euler")
        axes[0][j].set_title(f"D = {D:g} d", fontsize=9)
        axes[1][j].set_xlabel("x [d]")
    axes[0][0].set_ylabel("-v$_z$ [$\\sqrt{g d}$]")
    axes[1][0].set_ylabel("$\\phi$")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.report_dir, "orifice.png"), dpi=120)


if __name__ == "__main__":
    main()
