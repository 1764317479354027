#!/usr/bin/python3
"""The deposit of a finite mass on a rough slope in OpenFOAM (tests/openfoam/cases/slopeDeposit:
interFoam, 2-D, predictor off), with the local law and with the nonLocal option; called by ./run.

Each case is a copy of the test case with the chain's fitted constants
(validation/demToContinuum/chute/fit/granularRheologyCoeffs), the DEM's grains (d = 1 mm,
rhoS = 2500 kg/m3, k = K m g/d at K = 2e5), the normal-stress ratio r of the chain (eta against
sigma_yy), and the DEM block's height and bulk density. A case whose deposit.json exists is not
rerun; an interrupted one goes on from its last write (startFrom latestTime).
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
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.join(root, "validation", "demToContinuum"))
from common import children_cpu, openfoam_environment, read_coefficients, set_entries, write_json  # noqa: E402

D, RHO_S, G, K = 1e-3, 2500.0, 9.81, 2e5
K_SI = K * RHO_S * math.pi * D ** 3 / 6 * G / D
COEFFS = os.path.join(root, "validation", "demToContinuum", "chute", "fit", "granularRheologyCoeffs")
SOURCE = os.path.join(root, "tests", "openfoam", "cases", "slopeDeposit")


def parse_model(token):
    """'local' -> None; 'A' -> (A, 0, 1, 0); 'A:A_rest:I_A' -> the flow-dependent amplitude; 'A:A_rest:sS' ->
    the same by stress, sigma_A = S Pa."""
    if token == "local":
        return None
    fields = token.split(":")
    try:
        if len(fields) == 3 and fields[2].startswith("s"):
            return (float(fields[0]), float(fields[1]), 1.0, float(fields[2][1:]))
        parts = [float(x) for x in fields]
    except ValueError:
        parts = []
    if len(parts) == 1:
        return (parts[0], 0.0, 1.0, 0.0)
    if len(parts) != 3:
        raise SystemExit(f"--amplitudes: '{token}' is not 'local', A, A:A_rest:I_A or A:A_rest:s<sigma_A [Pa]>")
    return tuple(parts) + (0.0,)


def model_label(model):
    if model is None:
        return "local"
    A, resting, IA, stress = model
    if resting > 0 and stress > 0:
        return f"A{A:g}-rest{resting:g}-sigma{stress:g}"
    return f"A{A:g}" + (f"-rest{resting:g}-IA{IA:g}" if resting > 0 else "")


def prepare(case, angle, model, block_height, block_length, rho_bulk, ratio, end_time, dx, material_fraction):
    """A fresh copy of the test case at these parameters (model None: the local law)."""
    amplitude = model[0] if model else None
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(SOURCE, case)
    values = dict(d=D, rhoS=RHO_S, k=K_SI, angle=angle, rhoBulk=rho_bulk, normalStressRatio=ratio,
                  H0=block_height * D, L0=block_length * D, dx=dx * D, amplitude=amplitude or 0,
                  x0=10 * D, xUp=-40 * D, xDown=240 * D, height=30 * D)
    set_entries(os.path.join(case, "constant", "caseParameters"), {k: f"{v:.10g}" for k, v in values.items()})
    shutil.copy(COEFFS, os.path.join(case, "constant", "granularRheologyCoeffs"))
    tp = os.path.join(case, "constant", "transportProperties")
    text = open(tp).read()
    text, n = re.subn(r"^(\s*)mu\s+\$mu;", r'\1#include "granularRheologyCoeffs"', text, flags=re.M)
    assert n == 1
    if amplitude is None:
        text, n = re.subn(r"\n\s*nonLocal\s*\{[^}]*\}", "", text)
        assert n == 1
        os.remove(os.path.join(case, "0.orig", "fluidity.nu1"))
    else:
        extra = {"materialFraction": material_fraction} if material_fraction else {}
        if model[1] > 0:
            extra.update(restingAmplitude=model[1], amplitudeInertialNumber=model[2])
            if model[3] > 0:
                extra.update(amplitudeStress=model[3])
        for key, value in extra.items():
            text, n = re.subn(r"(\n(\s*)initialFluidity\s+local;[^\n]*)", rf"\1\n\2{key} {value:.10g};", text)
            assert n == 1
    open(tp, "w").write(text)
    set_entries(os.path.join(case, "system", "controlDict"), {"endTime": f"{end_time:g}"})


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--angle", type=float, default=23.0)
    parser.add_argument("--amplitudes", default="local,1.231",
                        help="comma-separated: 'local', an amplitude A, A:A_rest:I_A (the flow-dependent amplitude) "
                             "or A:A_rest:s<sigma_A [Pa]> (the same by stress)")
    parser.add_argument("--block-height", type=float, required=True, help="the DEM block's mass height in d")
    parser.add_argument("--block-length", type=float, default=40.0, help="in d")
    parser.add_argument("--phi", type=float, required=True, help="the DEM block's bulk solid fraction")
    parser.add_argument("--ratio", type=float, default=1.051, help="normal-stress ratio r (the chain's mean)")
    parser.add_argument("--end-time", type=float, default=6.0,
                        help="[s]; a mass still moving then (not at an end wall) goes on by as much again")
    parser.add_argument("--max-time", type=float, default=18.0, help="[s]: the latest it goes on to")
    parser.add_argument("--dx", type=float, default=1.0, help="cell size in d")
    parser.add_argument("--material-fraction", type=float, default=0.0,
                        help="the nonLocal option's materialFraction (0: its default)")
    parser.add_argument("--work", default=os.path.join(here, "output"))
    args = parser.parse_args()
    env = openfoam_environment(root)
    os.makedirs(args.work, exist_ok=True)
    models = [parse_model(a) for a in args.amplitudes.split(",")]
    for n, model in enumerate(models):
        amplitude = model[0] if model else None
        label = model_label(model)
        if amplitude is not None and args.material_fraction:
            label += f"-materialFraction{args.material_fraction:g}"
        case = os.path.join(args.work, f"a{args.angle:g}-{label}-dx{args.dx:g}")
        done = os.path.join(case, "summary.json")
        end_time = args.end_time
        mu_s = read_coefficients(COEFFS)["etaS"]
        if amplitude is None and args.ratio * math.tan(math.radians(args.angle)) > mu_s:
            # the local law has no stopping height: above its yield angle any layer flows, and the
            # mass runs to the end wall; a second shows it
            end_time = min(end_time, 1.0)
        if not os.path.exists(done):
            if not os.path.exists(os.path.join(case, "constant", "polyMesh")):
                prepare(case, args.angle, model, args.block_height, args.block_length, RHO_S * args.phi,
                        args.ratio, end_time, args.dx, args.material_fraction)
            print(f"[{n + 1}/{len(models)}] OpenFOAM {label} at {args.angle:g} deg, to {end_time:g} s "
                  f"(started {time.strftime('%H:%M')}; ~{100 * end_time / args.dx ** 3:.0f} s CPU; log {case}/log.interFoam)",
                  flush=True)
            before = children_cpu()
            while True:
                subprocess.run(["nice", "-n", "10", "./Allrun", "--no-plot"], cwd=case, env=env,
                               stdout=open(os.path.join(case, "log.Allrun"), "w"), stderr=subprocess.STDOUT)
                deposit = json.load(open(os.path.join(case, "deposit.json")))
                if deposit["u_max"] < 1e-3 or deposit.get("at_wall") or end_time + args.end_time > args.max_time + 1e-9:
                    break
                # still moving: on from the last write (startFrom latestTime) by another --end-time
                end_time += args.end_time
                print(f"    still moving at {deposit['time']:g} s (max |U| {deposit['u_max']:.2e} m/s): on to "
                      f"{end_time:g} s", flush=True)
                set_entries(os.path.join(case, "system", "controlDict"), {"endTime": f"{end_time:g}"})
            cpu = children_cpu() - before
            deposit.update(cpu_s=cpu, amplitude=amplitude, angle=args.angle, dx=args.dx,
                           resting_amplitude=model[1] if model else 0.0, amplitude_inertial_number=model[2] if model else 1.0,
                           amplitude_stress=model[3] if model else 0.0,
                           material_fraction=args.material_fraction if amplitude is not None else None,
                           check=open(os.path.join(case, "log.checkDeposit")).read().strip())
            write_json(done, deposit)
        summary = json.load(open(done))
        print(summary["check"], f"(CPU {summary['cpu_s']:.0f} s)", flush=True)


if __name__ == "__main__":
    main()
