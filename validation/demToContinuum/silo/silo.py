#!/usr/bin/python3
"""DEM-to-continuum for the silo (issue 14, deliverable 4); called by ./run.

  the DEM silos of validation/demSilo (granularSilo: quasi-2-D slab, rough
  frozen walls and floor, orifice D, fill kept constant by re-insertion)
  -> the OpenFOAM silo (tutorials/silo) at the same geometry in grain
     diameters, with the constants fitted from simple shear at the DEM's
     contact law (validation/demToContinuum/chute/fit: the chute's sweep, the
     same Silbert contact as the silo) and with the paper's constants
  -> W(D), the 2-D Beverloo C and k, and the velocity across the orifice,
     side by side -> results.md + PNGs.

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

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.dirname(here))
from common import Progress, fresh_case, openfoam_environment, run, write_json  # noqa: E402

sys.path.insert(0, os.path.join(root, "tutorials", "tools"))
import foamCase  # noqa: E402

K = 2e5
MU = 0.5
D_SI, RHO_S, G = 1e-3, 2500.0, 9.81
MASS = RHO_S * math.pi * D_SI ** 3 / 6
K_SI = K * MASS * G / D_SI
RATE_UNIT = MASS / (math.sqrt(D_SI / G) * D_SI)  # kg/(m s) per m/(d sqrt(d/g))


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


def set_entries(path, entries):
    text = open(path).read()
    for key, value in entries.items():
        text, n = re.subn(rf"^({key}\s+)[^;]*;", rf"\g<1>{value};", text, flags=re.M)
        assert n == 1, (path, key)
    open(path, "w").write(text)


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
    xs = sorted({round(centres[i][0], 9) for i in rows})
    alpha = {x: 0.0 for x in xs}
    flux = {x: 0.0 for x in xs}
    phiLaw = {x: 0.0 for x in xs}
    massLaw = {x: 0.0 for x in xs}
    for _, path in times:
        a = foamCase.read_internal_field(os.path.join(path, "alpha.grains"))
        U = foamCase.read_internal_field(os.path.join(path, "U"))
        phi = foamCase.read_internal_field(os.path.join(path, "solidFraction.nu1"), len(a))
        for i in rows:
            x = round(centres[i][0], 9)
            w = 1 / (2 * len(times))
            alpha[x] += a[i] * w
            flux[x] += a[i] * U[i][1] * w
            phiLaw[x] += a[i] * phi[i] * w
            massLaw[x] += a[i] * phi[i] * U[i][1] * w
    return [dict(x=(x - width * D_SI / 2) / D_SI, alpha=alpha[x],
                 vz=flux[x] / alpha[x] if alpha[x] > 1e-6 else 0.0,
                 phiLaw=phiLaw[x], massFluxLaw=massLaw[x]) for x in xs]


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
    parser.add_argument("--no-paper", action="store_true", help="skip the paper's constants")
    parser.add_argument("--mesh-check", type=float, nargs="*", default=[], metavar="D",
                        help="also run these orifices (d) with cells of dx/2 (our fit)")
    args = parser.parse_args()
    env = openfoam_environment(root)
    dem = dem_runs(args.dem)
    if not dem:
        sys.exit(f"silo: no granularSilo summaries in {args.dem}; run validation/demSilo/run first")
    variants = [args.coeffs] + ([] if args.no_paper else [None])
    steps = [(f"continuum D = {D:g} d, {'fit' if c else 'paper'}", 60) for D in dem for c in variants]
    steps += [(f"mesh check D = {D:g} d", 500) for D in args.mesh_check]
    progress = Progress(steps)
    results = {}
    for D, s in sorted(dem.items()):
        width = float(s["input"]["width"])
        caseArgs, width = mesh_for(D, width, args)
        rhoBulk = RHO_S * float(s["results"]["phi_bulk"])
        for c in variants:
            progress.begin(f"continuum D = {D:g} d, {'fit' if c else 'paper'}")
            results[(D, "fit" if c else "paper")] = continuum_silo(args.output, D, width, rhoBulk, c, caseArgs, env)
            progress.end()
    meshCheck = {}
    for D in args.mesh_check:
        s = dem[D]
        coarse, width = mesh_for(D, float(s["input"]["width"]), args)
        fine = argparse.Namespace(**dict(vars(coarse), dx=coarse.dx / 2))
        progress.begin(f"mesh check D = {D:g} d at {fine.dx:g} d")
        meshCheck[D] = continuum_silo(args.output, D, width, RHO_S * float(s["results"]["phi_bulk"]), args.coeffs,
                                      fine, env)
        progress.end()
    write_report(args, dem, results, meshCheck)


def write_report(args, dem, results, meshCheck):
    import numpy as np
    velocity = math.sqrt(G * D_SI)
    Ds = sorted(dem)
    Wdem = [dem[D]["results"]["W"]["mean"] for D in Ds]
    Wse = [dem[D]["results"]["W"]["stderr"] for D in Ds]
    rho = {D: dem[D]["results"]["rho_bulk"] for D in Ds}  # m d^-3, as the continuum's rhoBulk / (m d^-3)

    def continuum_W(D, c):
        r = results.get((D, c))
        return None if r is None else r["W"] / RATE_UNIT

    widths = " and ".join(sorted({"%g" % float(dem[D]["input"]["width"]) for D in Ds}, key=float))
    lines = ["# DEM to continuum: the silo (issue 14, deliverable 4)", "",
             f"Written by `validation/demToContinuum/silo/run` on {platform_line()}.", "",
             "DEM: `validation/demSilo` (granularSilo: quasi-2-D slab 4 d deep, periodic in depth, rough frozen "
             f"walls {widths} d apart and a rough frozen floor with a slot orifice of clear width D, fill 50 d kept by "
             "re-insertion; Silbert contact K = 2e5, e = 0.883, mu = 0.5; W from the re-insertion count, block "
             "errors). Continuum: `tutorials/silo` (interFoam, the model with `regularisation wellPosed`, "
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
             "| D [d] | DEM W | DEM B | continuum cells [d] | continuum W, our fit | error | continuum W, paper | "
             "error | DEM CPU s | continuum CPU s (fit, paper) |", "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for D, W, se in zip(Ds, Wdem, Wse):
        cells = []
        for c in ("fit", "paper"):
            Wc = continuum_W(D, c)
            cells += ["—", "—"] if Wc is None else [f"{Wc:.2f}", f"{100 * (Wc / W - 1):+.1f} %"]
        cpu = ", ".join(f"{results[(D, c)]['cpu']:.0f}" for c in ("fit", "paper") if (D, c) in results)
        dxCase = results[(D, "fit")]["dx"] if (D, "fit") in results else float("nan")
        lines.append(f"| {D:g} | {W:.2f} ± {se:.2f} | {W / (rho[D] * D ** 1.5):.3f} | {dxCase:g} | {cells[0]} | {cells[1]} | "
                     f"{cells[2]} | {cells[3]} | {dem[D]['metadata']['cpu_time_s']:.0f} | {cpu} |")
    lines += ["", "Goal (issue 14): W within 10 % of the DEM for every D >= 10 d."]
    big = [(D, continuum_W(D, "fit") / W - 1) for D, W in zip(Ds, Wdem) if D >= 10 and continuum_W(D, "fit")]
    if big:
        worst = max(big, key=lambda x: abs(x[1]))
        lines.append(f"Our fit: largest error at D >= 10 d {100 * worst[1]:+.1f} % (D = {worst[0]:g} d): "
                     f"{'met' if abs(worst[1]) <= 0.10 else 'NOT met'}.")

    # Beverloo fits W = C rho_b sqrt(g) (D - k)^(3/2), rho_b the DEM's (mean over the orifices).
    rhoMean = sum(rho.values()) / len(rho)
    lines += ["", "## Beverloo fit", "",
              "W = C rho_b sqrt(g) (D - k d)^(3/2), least squares (DEM: weighted by its block errors), "
              f"rho_b = {rhoMean:.4f} m d^-3 (the DEM's phi_bulk {rhoMean * math.pi / 6:.4f}):", "",
              "| source | C | k | orifices |", "|---|---:|---:|---|"]
    fits = {}
    if len(Ds) >= 3:
        (Cp, k), (Cse, kse) = beverloo_fit(Ds, Wdem, Wse)
        fits["DEM"] = (Cp, k)
        lines.append(f"| DEM | {Cp / rhoMean:.3f} ± {Cse / rhoMean:.3f} | {k:.2f} ± {kse:.2f} | "
                     f"{', '.join(f'{D:g}' for D in Ds)} |")
        for c in ("fit", "paper"):
            sel = [(D, continuum_W(D, c)) for D in Ds if continuum_W(D, c)]
            if len(sel) >= 3:
                (Cp, k), (Cse, kse) = beverloo_fit([x for x, _ in sel], [w for _, w in sel])
                fits[c] = (Cp, k)
                lines.append(f"| continuum, {'our fit' if c == 'fit' else 'paper'} | {Cp / rhoMean:.3f} ± "
                             f"{Cse / rhoMean:.3f} | {k:.2f} ± {kse:.2f} | {', '.join(f'{D:g}' for D, _ in sel)} |")

    if meshCheck:
        lines += ["", "## Mesh", "", "| D [d] | cells [d] | continuum W, our fit | change against the tutorial-style mesh |",
                  "|---:|---:|---:|---:|"]
        for D, fine in meshCheck.items():
            coarse = continuum_W(D, "fit")
            lines.append(f"| {D:g} | {fine['dx']:g} | {fine['W'] / RATE_UNIT:.2f} | "
                         f"{100 * (fine['W'] / RATE_UNIT / coarse - 1):+.1f} % |" if coarse else "")

    # Orifice: the DEM's phi and v_z across the slot against the continuum's.
    lines += ["", "## Across the orifice", "",
              "Mean over the slot |x| < D/2 of the solid fraction and of the vertical velocity (sqrt(g d)); DEM: "
              "1 d bins in the slab |z| < 1 d around the orifice plane; continuum: the two cell rows beside it.", "",
              "phi continuum = the bulk phi the incompressible solver carries (alpha phi_bulk); phi law = the model's "
              "own solid fraction at the local p and gammaDot (`writeFields on`, the inverse pressure law), which the "
              "solver does not use; W law = rho_s sum phi_law v_z dx over the slot, the rate the continuum's velocity "
              "would carry with that solid fraction (a diagnostic, not a solution).", "",
              "| D [d] | phi DEM | phi continuum | phi law | v_z DEM | v_z continuum (our fit) | W DEM | W law | error |",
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
    with open(os.path.join(args.report_dir, "results.md.tmp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(os.path.join(args.report_dir, "results.md.tmp"), os.path.join(args.report_dir, "results.md"))
    print("\n".join(lines))
    plots(args, dem, results, fits, rhoMean, velocity)


def platform_line():
    import subprocess
    cpu = subprocess.run(["sh", "-c", "lscpu | sed -n 's/^Model name: *//p' | head -1"], capture_output=True,
                         text=True).stdout.strip()
    return f"{cpu}, {os.cpu_count()} logical CPUs, load average {os.getloadavg()[0]:.1f}"


def plots(args, dem, results, fits, rhoMean, velocity):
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
    for c, style in (("fit", "s"), ("paper", "^")):
        sel = [D for D in Ds if (D, c) in results]
        ax.plot(sel, [results[(D, c)]["W"] / RATE_UNIT for D in sel], style, mfc="none",
                label=f"continuum, {'our fit' if c == 'fit' else 'paper'}")
    x = np.linspace(min(Ds) * 0.8, max(Ds) * 1.05, 100)
    for name, (Cp, k) in fits.items():
        ax.plot(x, Cp * np.clip(x - k, 0, None) ** 1.5, "-", lw=0.8,
                label=f"Beverloo {name}: C = {Cp / rhoMean:.2f}, k = {k:.2f}")
    ax.set_xlabel("D [d]")
    ax.set_ylabel("W [m g$^{1/2}$ d$^{-3/2}$]")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.report_dir, "W.png"), dpi=120)
    fig, axes = plt.subplots(2, len(Ds), figsize=(3 * len(Ds), 5), sharey="row", squeeze=False)
    for j, D in enumerate(Ds):
        prof = [r for r in dem[D]["profile"] if abs(r["x"]) < 1.5 * D / 2 + 2]
        axes[0][j].plot([r["x"] for r in prof], [-r["vz"] for r in prof], "k.-", label="DEM")
        axes[1][j].plot([r["x"] for r in prof], [r["phi"] for r in prof], "k.-", label="DEM")
        r = results.get((D, "fit"))
        if r:
            axes[0][j].plot([q["x"] for q in r["profile"]], [-q["vz"] / velocity for q in r["profile"]], "s-",
                            mfc="none", label="continuum (our fit)")
            axes[1][j].plot([q["x"] for q in r["profile"]],
                            [q["alpha"] * dem[D]["results"]["phi_bulk"] for q in r["profile"]], "s-", mfc="none",
                            label="continuum (our fit)")
        axes[0][j].set_title(f"D = {D:g} d", fontsize=9)
        axes[1][j].set_xlabel("x [d]")
    axes[0][0].set_ylabel("-v$_z$ [$\\sqrt{g d}$]")
    axes[1][0].set_ylabel("$\\phi$")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.report_dir, "orifice.png"), dpi=120)


if __name__ == "__main__":
    main()
