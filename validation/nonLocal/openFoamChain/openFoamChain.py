#!/usr/bin/python3
"""The chain's steady DEM chutes in OpenFOAM with the local and the non-local model
(validation/nonLocal/run --openfoam; the 1-D table of ../results.md, on the mesh).

For each of the chain's 8 steady DEM chutes (validation/demToContinuum/chute/dem) and
each model -- the local law (no nonLocal sub-dictionary), the non-local law at A from
the DEM's stop/flow brackets and at A from the steady velocities (both read from
../results.md, the calibration's report) -- it copies tests/openfoam/cases/nonLocalChute
(interFoam, one column of 32 + 8 cells, periodic along the slope, air above) to a work
folder and sets there: the layer height = the DEM's mass height, theta, rho = rhoS x the
DEM's bulk phi, the chain's fitted constants (#include "granularRheologyCoeffs"),
normalStressRatio r = the chain's sigma_zz/p per state (as the 1-D table), A.

Start: the non-local runs from the 1-D local layer, the local runs from the 1-D non-local
layer at the brackets' A (so that each run has a transient to go through, not its own
answer), air at rest; initialFluidity local. Steady: interFoam runs to T (2 s at h = 10 d,
4 s at h = 20 d, writes every T/8); while u_s changed by more than STEADY over the last
write interval, it continues from its latest write for another T (up to MAX_END). Each run
is judged against the DEM and against the 1-D layer of the same model (layerFlowProfile
non-local-chute on 4001 nodes, amplitude 0 for the local law: the check of the mesh
solution). Each run's result goes atomically into runs/<state>-<model>.json and is skipped
when there (resume); progress with an ETA on stderr. Then results.md and us.png.

  openFoamChain.py                  every state and model, the worst run on 64-256 cells (about 20 min)
  openFoamChain.py --report         only results.md and us.png, from runs/
  openFoamChain.py --quick --work W --runs R --tolerance X
                                    the reduced check (ctest): h = 10 d at 25 deg, local and
                                    non-local (A of the brackets), exit 1 if an OpenFOAM u_s is
                                    not within X of its 1-D layer or not steady
"""

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
nonLocalDir = os.path.dirname(here)
root = os.path.abspath(os.path.join(nonLocalDir, "..", ".."))
sys.path.insert(0, nonLocalDir)
import analysis  # noqa: E402  (constants, the chain's r, the 1-D layers: the calibration's own functions)
import amplitude as flowDependent  # noqa: E402  (the flow-dependent amplitude's options and h_stop)

chain, chainReport = analysis.chain, analysis.chainReport
sys.path.insert(0, os.path.join(root, "validation", "demToContinuum"))
from common import Progress, children_cpu, openfoam_environment, set_entries, write_json  # noqa: E402
sys.path.insert(0, os.path.join(root, "tutorials", "tools"))
import foamCase  # noqa: E402

D, G, V = chain.D, chain.G, chain.VELOCITY_UNIT
CASE = os.path.join(root, "tests", "openfoam", "cases", "nonLocalChute")
STEADY = 1e-3        # |change of u_s| / u_s over the last write interval below which a run is steady
MAX_END = 4          # at most MAX_END x T of simulated time
N_CELLS, N_AIR = 32, 8
POINTS = 4001        # nodes of the 1-D layers (as ../results.md's table)


def amplitudes():
    """A from the brackets, A from the velocities, the flow-dependent amplitude (A, A_rest, I_A) fitted with
    mu_s = etaS and the same by stress (A, A_rest, sigma_A [Pa]; fitted without h_start), as the calibration
    wrote them (../calibration.json, validation/nonLocal/run --analysis)."""
    path = os.path.join(nonLocalDir, "calibration.json")
    if not os.path.exists(path):
        raise SystemExit(f"openFoamChain: {path} is missing: run validation/nonLocal/run --analysis first")
    c = json.load(open(path))
    F = next(F for F in c["flowDependent"] if not F["etaSFree"])
    S = next(F for F in c["flowDependent"] if F.get("amplitudeStress", 0) > 0 and not F["withStart"])
    # rounded as the calibration's report prints them (the runs use what a user would read there)
    g3 = lambda x: float(f"{x:.3g}")  # noqa: E731
    return (round(c["amplitudeBrackets"], 3), round(c["amplitudeVelocities"], 3),
            (g3(F["amplitude"]), g3(F["restingAmplitude"]), g3(F["amplitudeInertialNumber"])),
            (g3(S["amplitude"]), g3(S["restingAmplitude"]), g3(S["amplitudeStress"])))


def states(only=None):
    """The chain's steady DEM chutes: DEM summary, bulk bins (as chain.py), r, rho."""
    ratios = analysis.chain_ratios()
    out = []
    for path in sorted(os.listdir(os.path.join(analysis.chainDir, "dem"))):
        m = re.match(r"^h(\d+)a(\d+)t\d+\.json$", path)
        if not m or (only and (int(m.group(1)), int(m.group(2))) not in only):
            continue
        c = chain.read_chute(os.path.join(analysis.chainDir, "dem", path[:-5]))
        r = c["summary"]["results"]
        h, a = int(c["summary"]["input"]["height"]), int(c["summary"]["input"]["angle"])
        out.append(dict(c, name=f"h{h}a{a}", h=h, angle=a, height=r["height"], rho=chain.RHO_S * r["bulk_phi"],
                        ratio=ratios[(h, a)], us=r["surface_velocity"]))
    return out


def layer1d(consts, s, amplitude, flow=None, points=POINTS):
    return analysis.layer(dict(consts, _rho=s["rho"]), s["ratio"], s["height"], s["angle"], amplitude,
                          points=points, model=flowDependent.flow_options(flow))


def reference(layer, z):
    """What a run keeps of its 1-D layer: u_s and u at the run's granular cell centres (keeps runs/ small)."""
    return dict(surface=layer["surface"], cpu=layer["cpu"], points=POINTS,
                uAtCells=[chainReport.interpolate(layer["z"], layer["u"], zc) for zc in z])


def run(command, case, log, env):
    """Run an OpenFOAM application in the case (nice 10); its CPU seconds."""
    before = children_cpu()
    with open(os.path.join(case, log), "a") as out:
        status = subprocess.run(["nice", "-n", "10"] + [str(c) for c in command], cwd=case, env=env,
                                stdout=out, stderr=subprocess.STDOUT).returncode
    if status != 0:
        tail = open(os.path.join(case, log)).read()[-1500:]
        raise RuntimeError(f"{command[0]} failed in {case} (status {status}):\n{tail}")
    return children_cpu() - before


def set_internal_field(path, values, kind, pattern):
    text, n = re.subn(r"internalField\s+uniform\s+" + pattern + r"\s*;[^\n]*",
                      lambda m: f"internalField   nonuniform List<{kind}> {len(values)}\n(\n"
                      + "\n".join(values) + "\n);", open(path).read())
    if n != 1:
        raise RuntimeError(f"{path}: no uniform internalField to replace")
    open(path, "w").write(text)


def surface_velocity(case, timeDir, z, height):
    """u_x of the granular cells extrapolated to the free surface (as the case's checkProfile)."""
    U = foamCase.read_internal_field(os.path.join(timeDir, "U"), len(z))
    cells = sorted((zc, u[0]) for zc, u in zip(z, U) if zc < height)
    (z1, u1), (z2, u2) = cells[-2], cells[-1]
    return u2 + (u2 - u1) * (height - z2) / (z2 - z1), cells


def openfoam(work, s, model, amplitude, consts, start, endTime, env, log=print, cells=N_CELLS, flow=None):
    """One OpenFOAM run of state s with the model (amplitude None: the local law; flow: (A_rest, I_A) of the
    flow-dependent amplitude) on `cells` cells across the layer; returns its result."""
    case = os.path.join(work, f"{s['name']}-{model}" + ("" if cells == N_CELLS else f"-{cells}"))
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(CASE, case)
    H = s["height"] * D
    set_entries(os.path.join(case, "constant", "caseParameters"), dict(
        d=f"{D:.10g}", rhoS=f"{chain.RHO_S:.10g}", k=f"{chain.K_SI:.10g}", mu=f"{chain.MU:.10g}",
        rhoBulk=f"{s['rho']:.10g}", angle=f"{s['angle']:.10g}", height=f"{H:.10g}", airHeight=f"{H / 4:.10g}",
        amplitude=f"{amplitude or 0:.10g}", gravity=f"{G:.10g}", nCells=cells, nAirCells=cells * N_AIR // N_CELLS,
        **({} if flow is None else dict(restingAmplitude=f"{flow[0]:.10g}", amplitudeInertialNumber=f"{flow[1]:.10g}")),
        **({} if flow is None or len(flow) < 3 else dict(amplitudeStress=f"{flow[2]:.10g}"))))
    shutil.copy(analysis.COEFFS, os.path.join(case, "constant", "granularRheologyCoeffs"))
    tp = os.path.join(case, "constant", "transportProperties")
    text = open(tp).read()
    text, n1 = re.subn(r"^(\s*)mu\s+\$mu;", r'\1#include "granularRheologyCoeffs"', text, flags=re.M)
    text, n2 = re.subn(r"^(\s*)(nuMin\s)", rf"\1normalStressRatio {s['ratio']:.10g};\n\1\2", text, flags=re.M)
    if (n1, n2) != (1, 1):
        raise RuntimeError(f"{tp}: mu or nuMin not found once")
    if amplitude is None:  # the local law: the option absent
        text, n = re.subn(r"\n\s*nonLocal\s*\{[^}]*\}", "", text)
        if n != 1:
            raise RuntimeError(f"{tp}: no nonLocal sub-dictionary to remove")
    open(tp, "w").write(text)
    cd = os.path.join(case, "system", "controlDict")
    set_entries(cd, dict(endTime=f"{endTime:g}", writeInterval=f"{endTime / 8:g}"))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    cpuMesh = 0.0
    for app in (["blockMesh"], ["setFields"], ["postProcess", "-func", "writeCellCentres", "-time", "0"]):
        cpuMesh += run(app, case, "log." + app[0], env)
    z = foamCase.read_internal_field(os.path.join(case, "0", "Cz"))
    u0 = [chainReport.interpolate(start["z"], start["u"], zc) if zc < H else 0.0 for zc in z]
    set_internal_field(os.path.join(case, "0", "U"), [f"({u:.10g} 0 0)" for u in u0], "vector", r"\([^)]*\)")
    cpu, t, restarts = 0.0, 0.0, 0
    history = []  # (t, u_s) at each write
    while True:
        cpu += run(["interFoam"], case, "log.interFoam", env)
        times = foamCase.time_directories(case)
        history = [(tw, surface_velocity(case, d, z, H)[0]) for tw, d in times[1:]]
        (tPrev, uPrev), (t, uLast) = history[-2], history[-1]
        change = (uLast - uPrev) / uLast
        if abs(change) < STEADY or t >= MAX_END * endTime - 1e-9:
            break
        log(f"    {s['name']}-{model}: u_s changed by {100 * change:+.3f} % over {tPrev:g}-{t:g} s: "
            f"continued to {t + endTime:g} s")
        set_entries(cd, dict(startFrom="latestTime", endTime=f"{t + endTime:g}"))
        if amplitude is not None and restarts == 0:  # continue with the fluidity written, not a new local start
            text = open(tp).read()
            text, n = re.subn(r"initialFluidity\s+local;", "initialFluidity read;", text)
            if n != 1:
                raise RuntimeError(f"{tp}: initialFluidity local not found once")
            open(tp, "w").write(text)
        restarts += 1
    warnings = [l.strip() for l in open(os.path.join(case, "log.interFoam")) if "ChialvoSunSundaresan: warning" in l]
    latest = foamCase.time_directories(case)[-1][1]
    us, _ = surface_velocity(case, latest, z, H)
    alpha = foamCase.read_internal_field(os.path.join(latest, "alpha.grains"), len(z))
    U = foamCase.read_internal_field(os.path.join(latest, "U"), len(z))
    grains = sorted((zc, u[0]) for zc, u, a in zip(z, U, alpha) if a >= 0.5)
    gMin = None
    if amplitude is not None:
        gMin = min(foamCase.read_internal_field(os.path.join(latest, "fluidity.nu1"), len(z)))
    for _, d in foamCase.time_directories(case)[1:-1]:  # keep the case small: mesh, 0 and the last time
        shutil.rmtree(d)
    return dict(state=s["name"], model=model, amplitude=amplitude, flow=flow, ratio=s["ratio"], height=H, angle=s["angle"],
                rho=s["rho"], z=[zc for zc, _ in grains], u=[u for _, u in grains], surface=us,
                change=change, tPrev=tPrev, t=t, history=history, cpu=cpu, cpuMesh=cpuMesh, cells=cells,
                warnings=warnings, fluidityMin=gMin, restarts=restarts)


MODELS = ("local", "nonLocal", "nonLocalVelocity", "nonLocalFlowDependent", "nonLocalByStress")


def models(A):
    """(name, A, (A_rest, I_A[, sigma_A]) or None) of each model."""
    Ah, Av, (Af, rest, IA), (As, restS, sigma) = A
    return [("local", None, None), ("nonLocal", Ah, None), ("nonLocalVelocity", Av, None),
            ("nonLocalFlowDependent", Af, (rest, IA)), ("nonLocalByStress", As, (restS, 1.0, sigma))]


def end_time(s):
    return 2.0 if s["h"] <= 10 else 4.0


def compute(runsDir, work, only, modelList, log):
    consts = analysis.constants()
    A = amplitudes()
    todo = [(s, m, a, f) for s in states(only) for m, a, f in models(A) if m in modelList]
    estimate = lambda s: 15.0 if s["h"] <= 10 else 40.0  # noqa: E731  (s per run, measured ~; scaled by the ETA)
    progress = Progress([(f"{s['name']} {m}", estimate(s)) for s, m, _, _ in todo])
    env = openfoam_environment(root)
    os.makedirs(runsDir, exist_ok=True)
    for s, m, a, f in todo:
        path = os.path.join(runsDir, f"{s['name']}-{m}.json")
        progress.begin(f"{s['name']} (h = {s['h']} d, theta = {s['angle']} deg) {m}" +
                       (f" A = {a:g}" if a is not None else ""))
        if os.path.exists(path):
            if same_inputs(json.load(open(path)), s, a, f):
                progress.end(skipped=True)
                continue
            log(f"    {os.path.basename(path)}: run at other constants or another DEM state: run again")
        own = layer1d(consts, s, a or 0.0, f)
        start = layer1d(consts, s, A[0] if a is None else 0.0)
        result = openfoam(work, s, m, a, consts, start, end_time(s), env, log=log, flow=f)
        result["reference"] = reference(own, result["z"])
        result["startSurface"] = start["surface"]
        result["meshError"] = result["surface"] / own["surface"] - 1
        write_json(path, result)
        log(f"    u_s {result['surface']:.4f} m/s, 1-D {own['surface']:.4f} m/s ({100 * result['meshError']:+.2f} %), "
            f"DEM {s['us'] * V:.4f} m/s; change {100 * result['change']:+.4f} % over {result['tPrev']:g}-"
            f"{result['t']:g} s; CPU {result['cpu']:.1f} s")
        progress.end()
    return A


def inputs(x):
    """What a stored run was made at: the model's constants and the state's height [m], angle, rho and r (a new
    calibration, or a DEM state run again, makes a run stale)."""
    return x["amplitude"], x.get("flow"), x["height"], x["angle"], x["rho"], x["ratio"]


def same_inputs(x, s, amplitude, flow):
    """Whether the stored run x is this state's with this model (as openfoam() stores them)."""
    return inputs(x) == (amplitude, None if flow is None else list(flow), s["height"] * D, s["angle"], s["rho"],
                         s["ratio"])


REFINED = ("nonLocal", "nonLocalFlowDependent", "nonLocalByStress")  # the models whose worst run is refined


def refine(runsDir, work, log, levels=(2 * N_CELLS, 4 * N_CELLS, 8 * N_CELLS)):
    """Each refined model's run with the largest |mesh error| again on 2, 4 and 8 times the cells
    (runs/<state>-<model>-<cells>.json): does the mesh error fall as a discretisation error would?"""
    for model in REFINED:
        for cells in levels:
            refine_one(runsDir, work, log, cells, model)


def refine_one(runsDir, work, log, cells, model):
    R = {k: x for k, x in load(runsDir).items() if k[1] == model}
    if not R:
        return
    (name, m), x = max(R.items(), key=lambda kv: abs(kv[1]["meshError"]))
    path = os.path.join(runsDir, f"{name}-{m}-{cells}.json")
    if os.path.exists(path) and inputs(json.load(open(path))) == inputs(x):
        return
    consts, A = analysis.constants(), amplitudes()
    s = next(s for s in states() if s["name"] == name)
    a, f = x["amplitude"], x.get("flow")
    log(f"refine: {name} {m} on {cells} cells (on {N_CELLS}: {100 * x['meshError']:+.2f} %)")
    start = layer1d(consts, s, A[0] if a is None else 0.0)
    result = openfoam(work, s, m, a, consts, start, end_time(s), openfoam_environment(root), log=log, cells=cells,
                      flow=f)
    result["reference"] = reference(layer1d(consts, s, a or 0.0, f), result["z"])
    result["startSurface"] = start["surface"]
    result["meshError"] = result["surface"] / x["reference"]["surface"] - 1
    write_json(path, result)
    log(f"    u_s {result['surface']:.4f} m/s ({100 * result['meshError']:+.2f} % against the 1-D layer), change "
        f"{100 * result['change']:+.4f} % over {result['tPrev']:g}-{result['t']:g} s; CPU {result['cpu']:.1f} s")


def load(runsDir, only=None):
    out = {}
    for s in states(only):
        for m in MODELS:
            path = os.path.join(runsDir, f"{s['name']}-{m}.json")
            if os.path.exists(path):
                out[(s["name"], m)] = json.load(open(path))
    return out


def pct(x):
    return f"{100 * x:+.1f} %"


def machine():
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")),
               "unknown CPU")
    return f"{cpu}, {os.cpu_count()} vCPUs shared with other jobs (load average {os.getloadavg()[0]:.1f})"


def report(runsDir, outDir):
    A = amplitudes()
    ss = states()
    R = load(runsDir)
    names = dict(local="local", nonLocal=f"non-local A = {A[0]:.3f} (brackets)",
                 nonLocalVelocity=f"non-local A = {A[1]:.3f} (velocities)",
                 nonLocalFlowDependent=f"flow-dependent A = {A[2][0]:.3g}, A_rest = {A[2][1]:.3g}, "
                                       f"I_A = {A[2][2]:.3g}",
                 nonLocalByStress=f"by stress A = {A[3][0]:.3g}, A_rest = {A[3][1]:.3g}, sigma_A = {A[3][2]:.3g} Pa")
    lines = []
    w = lines.append
    w("# The chain's steady DEM chutes in OpenFOAM: local and non-local\n")
    w(f"Written by `validation/nonLocal/run --openfoam` (`openFoamChain.py`; `--report`: from the committed "
      f"`runs/`) on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {machine()}; every solver at nice 10, "
      f"one at a time.\n")
    w("**Question.** Does the OpenFOAM model, local and with its `nonLocal` option, give on the mesh what the "
      "1-D layers of [`../results.md`](../results.md) (\"The chain's steady DEM chutes: local and non-local 1-D "
      "layers\") give, and so the same comparison with the DEM?\n")
    w(f"**Set-up.** `tests/openfoam/cases/nonLocalChute` copied per run (interFoam, momentum predictor on with "
      f"`fluxVelocity`, one column of {N_CELLS} cells across the layer and {N_AIR} in the air above, periodic "
      f"along the slope, gravity along it by `bodyAcceleration`; g = 0 at the base, t0 = 5 ms), with the "
      f"chain's fit (`validation/demToContinuum/chute/fit/granularRheologyCoeffs`, eta against sigma_zz: "
      f"`normalStressRatio` r = the chain's sigma_zz/p per state), layer height = the DEM's mass height, rho = "
      f"rhoS x the DEM's bulk phi, d = 1 mm, k = {chain.K_SI:.4g} N/m. Models: local (no `nonLocal` "
      f"sub-dictionary), non-local at A = {A[0]:g} (the DEM's stop/flow brackets) and A = {A[1]:g} (the "
      f"velocities' least squares), and the flow-dependent amplitude (`restingAmplitude` {A[2][1]:g}, "
      f"`amplitudeInertialNumber` {A[2][2]:g}, A = {A[2][0]:g}: the joint fit with mu_s = etaS) and the same by "
      f"stress (`restingAmplitude` {A[3][1]:g}, `amplitudeStress` {A[3][2]:g} Pa, A = {A[3][0]:g}), all from "
      f"`../calibration.json` (the calibration's fits, rounded as `../results.md` prints them). Start: the non-local runs from the 1-D "
      f"local layer, the local runs from the 1-D non-local layer at A = {A[0]:g} (each run goes through a "
      f"transient; air at rest, `initialFluidity local`). Steady: run to T = 2 s (h = 10 d) or 4 s (h = 20 d), "
      f"written every T/8, continued by T while u_s changed by more than {100 * STEADY:g} % over the last "
      f"write interval (at most {MAX_END} T). 1-D: `layerFlowProfile non-local-chute` on {POINTS} nodes at the "
      f"same constants, r and model (A = 0: the local law). u_s of OpenFOAM: the "
      f"granular cells' u extrapolated to the free surface (as the case's `checkProfile`). CPU: interFoam's "
      f"(blockMesh, setFields excluded).\n")
    w("## u_s against the DEM: OpenFOAM and 1-D side by side\n")
    w("Surface velocity in sqrt(g d) (= {:.4f} m/s) and its error against the DEM's.\n".format(V))
    head = "| h | theta | r | DEM u_s |"
    for m in names:
        head += f" {names[m]}: OpenFOAM | 1-D |"
    w(head)
    w("|---|---|---|---|" + "---|---|" * len(names))
    errors = {m: ([], []) for m in names}
    for s in ss:
        row = f"| {s['h']} | {s['angle']} | {s['ratio']:.3f} | {s['us']:.3g} |"
        for m in names:
            x = R.get((s["name"], m))
            if not x:
                row += " — | — |"
                continue
            uo, u1 = x["surface"] / V, x["reference"]["surface"] / V
            errors[m][0].append(uo / s["us"] - 1)
            errors[m][1].append(u1 / s["us"] - 1)
            row += f" {uo:.3g} ({pct(uo / s['us'] - 1)}) | {u1:.3g} ({pct(u1 / s['us'] - 1)}) |"
        w(row)
    rms = lambda e: math.sqrt(sum(x * x for x in e) / len(e)) if e else float("nan")  # noqa: E731
    w("\nr.m.s. error against the DEM over the states: " + "; ".join(
        f"{names[m]}: OpenFOAM {100 * rms(errors[m][0]):.1f} %, 1-D {100 * rms(errors[m][1]):.1f} %"
        for m in names if errors[m][0]) + ".\n")
    w("## The mesh solution against the 1-D layer of the same model, steadiness, cost\n")
    w("OpenFOAM u_s / 1-D u_s - 1; L2: r.m.s. of u_OpenFOAM - u_1-D over the granular cells, over the 1-D u_s; "
      "change: (u_s(t) - u_s(t - interval)) / u_s over the last write interval; CPU: interFoam's seconds.\n")
    w("| h | theta | model | OpenFOAM u_s [m/s] | 1-D u_s [m/s] | mesh error | L2 | started at u_s [m/s] | "
      "change of u_s (interval [s]) | end time [s] | CPU [s] |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    worst, cpuAll, worstChange = {}, 0.0, 0.0
    for s in ss:
        for m in names:
            x = R.get((s["name"], m))
            if not x:
                continue
            ref = x["reference"]
            L2 = math.sqrt(sum((u - u1) ** 2 for u, u1 in zip(x["u"], ref["uAtCells"])) / len(x["u"])) \
                / ref["surface"]
            worst[m] = max(worst.get(m, 0.0), abs(x["meshError"]))
            worstChange = max(worstChange, abs(x["change"]))
            cpuAll += x["cpu"]
            w(f"| {s['h']} | {s['angle']} | {names[m]} | {x['surface']:.4f} | {ref['surface']:.4f} | "
              f"{100 * x['meshError']:+.2f} % | {100 * L2:.2f} % | {x['startSurface']:.4f} | "
              f"{100 * x['change']:+.4f} % ({x['tPrev']:g}–{x['t']:g}) | {x['t']:g} | {x['cpu']:.1f} |")
    w("\nLargest |mesh error|: " + ", ".join(f"{names[m]} {100 * v:.2f} %" for m, v in worst.items()) +
      f"; largest |change of u_s| over the last interval {100 * worstChange:.3f} %; {len(R)} runs, "
      f"{cpuAll:.0f} s of interFoam CPU in all.\n")
    # refinements of the runs in the table (made at their inputs: a stale one, of an earlier calibration, is left out)
    fine = [y for y in (json.load(open(os.path.join(runsDir, f))) for f in sorted(os.listdir(runsDir))
                        if re.match(r"^h\d+a\d+-\w+-\d+\.json$", f))
            if (y["state"], y["model"]) in R and inputs(y) == inputs(R[(y["state"], y["model"])])]
    for key in sorted({(y["state"], y["model"]) for y in fine}, key=lambda k: list(names).index(k[1])):
        y0 = next(y for y in fine if (y["state"], y["model"]) == key)
        series = [R[key]] + sorted((y for y in fine if (y["state"], y["model"]) == key), key=lambda y: y["cells"])
        s0 = next(s for s in ss if s["name"] == y0["state"])
        fine1d = layer1d(analysis.constants(), s0, y0["amplitude"] or 0.0, y0.get("flow"),
                         points=16 * POINTS - 15)["surface"]
        w(f"**Mesh refinement** of the model's largest mesh error ({y0['state']}, {names[y0['model']]}): OpenFOAM u_s against "
          f"the 1-D layer's (the 1-D u_s itself changes by {100 * (fine1d / y0['reference']['surface'] - 1):+.3f} % "
          f"from {POINTS} to {16 * POINTS - 15} nodes), the difference from the next coarser mesh, the change of "
          "u_s over the last interval, CPU:\n")
        w("| cells across the layer | u_s [m/s] | mesh error | difference from the coarser mesh | "
          "change of u_s (interval [s]) | CPU [s] |")
        w("|---|---|---|---|---|---|")
        for i, y in enumerate(series):
            step = "" if i == 0 else f"{100 * (y['meshError'] - series[i - 1]['meshError']):+.2f} points"
            w(f"| {y['cells']} | {y['surface']:.5f} | {100 * y['meshError']:+.2f} % | {step} | "
              f"{100 * y['change']:+.4f} % ({y['tPrev']:g}–{y['t']:g}) | {y['cpu']:.1f} |")
        if len(series) >= 3:
            e = [y["meshError"] for y in series[-3:]]
            ratio = (e[0] - e[1]) / (e[1] - e[2]) if e[1] != e[2] else float("nan")
            if ratio > 1:
                p = math.log(ratio) / math.log(2)
                limit = e[2] - (e[1] - e[2]) / (ratio - 1)
                hOver = s0["height"] / flowDependent.model_stopping(
                    analysis.constants(), y0["amplitude"], y0.get("flow"), s0["ratio"], [s0["angle"]],
                    tolerance=1e-4)[0]
                verdict = ("so the mesh solution converges to the 1-D reference" if abs(limit) < 0.005 else
                           "so the mesh solution converges, but not to the 1-D reference: the limit of the discrete "
                           "equations differs from the 1-D model's in this layer near its h_stop "
                           f"(h/h_stop = {hOver:.2f} in the 1-D model); not resolved here")
                w(f"\nFrom the three finest meshes: the differences fall at order {p:.2f}, and Richardson's "
                  f"extrapolation puts the mesh-converged u_s {100 * limit:+.1f} % from the 1-D layer's, {verdict}.")
            else:
                w("\nThe differences between the meshes do not fall: no order, no extrapolation.")
        w("")
    bad = [f"{k[0]} {k[1]}: {x['warnings'][:1]}" for k, x in R.items() if x["warnings"]]
    neg = [f"{k[0]} {k[1]}" for k, x in R.items() if x["fluidityMin"] is not None and x["fluidityMin"] < 0]
    w(f"Set-up warnings of the model: {'none' if not bad else '; '.join(bad)}. Negative fluidity at the end: "
      f"{'none' if not neg else ', '.join(neg)}.\n")
    w("![u_s: DEM against OpenFOAM and the 1-D layers](us.png)\n")
    with open(os.path.join(outDir, "results.md.tmp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(os.path.join(outDir, "results.md.tmp"), os.path.join(outDir, "results.md"))
    plot(ss, R, names, outDir)


def plot(ss, R, names, outDir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(12, 5))
    colours = dict(local="tab:red", nonLocal="tab:blue", nonLocalVelocity="tab:cyan", nonLocalFlowDependent="tab:green",
                   nonLocalByStress="tab:purple")
    top = max(s["us"] for s in ss) * 1.15
    for m in names:
        dem = [s["us"] for s in ss if (s["name"], m) in R]
        of = [R[(s["name"], m)]["surface"] / V for s in ss if (s["name"], m) in R]
        one = [R[(s["name"], m)]["reference"]["surface"] / V for s in ss if (s["name"], m) in R]
        ax[0].plot(dem, of, "o", color=colours[m], label=f"{names[m]}: OpenFOAM")
        ax[0].plot(dem, one, "x", color=colours[m], ms=9, label=f"{names[m]}: 1-D")
        ax[1].plot(range(len(of)), [100 * (a / b - 1) for a, b in zip(of, one)], "o-", color=colours[m],
                   label=names[m])
    ax[0].plot([0, top], [0, top], "k-", lw=0.8, label="= DEM")
    ax[0].plot([0, top], [0, 1.05 * top], "k:", lw=0.8)
    ax[0].plot([0, top], [0, 0.95 * top], "k:", lw=0.8, label="±5 %")
    ax[0].set_xlabel("DEM u_s [sqrt(g d)]")
    ax[0].set_ylabel("model u_s [sqrt(g d)]")
    ax[0].set_title("The chain's steady DEM chutes: u_s")
    ax[0].legend(fontsize=7)
    ax[1].set_xticks(range(len(ss)))
    ax[1].set_xticklabels([f"{s['h']} d, {s['angle']}°" for s in ss], rotation=45, fontsize=8)
    ax[1].axhline(0, color="k", lw=0.8)
    ax[1].set_ylabel("OpenFOAM u_s / 1-D u_s - 1 [%]")
    ax[1].set_title(f"Mesh solution ({N_CELLS} cells) against the 1-D layer")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(outDir, "us.png"), dpi=100)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--report", action="store_true", help="only results.md and us.png, from runs/")
    parser.add_argument("--quick", action="store_true", help="the reduced check: h = 10 d at 25 deg, local and "
                        "non-local at the brackets' A")
    parser.add_argument("--runs", default=os.path.join(here, "runs"), help="folder of the per-run JSON results")
    parser.add_argument("--work", default=os.path.join(here, "output"), help="folder of the OpenFOAM cases")
    parser.add_argument("--tolerance", type=float, default=0.03, help="--quick: max |u_s/u_s(1-D) - 1|")
    args = parser.parse_args()
    log = lambda text: print(text, file=sys.stderr, flush=True)  # noqa: E731
    if args.quick:
        compute(args.runs, args.work, [(10, 25)], ("local", "nonLocal"), log)
        ok = True
        for (name, m), x in load(args.runs, [(10, 25)]).items():
            passed = abs(x["meshError"]) <= args.tolerance and abs(x["change"]) < STEADY and not x["warnings"] \
                and (x["fluidityMin"] is None or x["fluidityMin"] >= 0)
            print(f"{name} {m}: OpenFOAM u_s {x['surface']:.5f} m/s against the 1-D layer's "
                  f"{x['reference']['surface']:.5f} ({100 * x['meshError']:+.2f} %, tolerance "
                  f"{100 * args.tolerance:g} %; started at {x['startSurface']:.5f}), change "
                  f"{100 * x['change']:+.4f} % over {x['tPrev']:g}-{x['t']:g} s (< {100 * STEADY:g} %), "
                  f"warnings {len(x['warnings'])}: {'PASS' if passed else 'FAIL'}")
            ok &= passed
        return 0 if ok else 1
    if not args.report:
        compute(args.runs, args.work, None, MODELS, log)
        refine(args.runs, args.work, log)
    report(args.runs, here)
    log(f"openFoamChain: {here}/results.md, us.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
