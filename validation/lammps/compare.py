#!/usr/bin/python3
"""Run the same simple-shear states with granularShear and with LAMMPS and
print a Markdown table of p, tau, eta, Z (mean +- block-average standard
error) side by side, with pass/fail per state.

Both engines get identical inputs computed here, independently of either
engine: k_n = 1, k_t = 2/7, gamma_n from e = 0.7 with the paper's formula,
dt = t_c/50, d = rho_s = 1, and the same initial packing (granularShear
writes it with --write-data, LAMMPS reads it). Agreement: the means differ by
less than 3 combined standard errors or 3 % of the mean, whichever is larger.

Usage: compare.py [--particles 2000] [--strain 10] [--transient 3] [--jobs 2]
                  [--quick] [--out results.md]
"""
import argparse
import concurrent.futures
import datetime
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

from shearCommon import DT_FRACTION, KT_RATIO, RESTITUTION, contact_parameters, machine, publish

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# (mu, phi, shear rate): six mu = 0.5 states across phi = 0.55-0.61 and
# gamma_hat = 1e-3-1e-2, plus mu = 0.1 and mu = 0.
STATES = [
    (0.5, 0.55, 1e-2), (0.5, 0.55, 1e-3),
    (0.5, 0.58, 1e-2), (0.5, 0.58, 1e-3),
    (0.5, 0.61, 1e-2), (0.5, 0.61, 1e-3),
    (0.1, 0.58, 1e-2), (0.0, 0.58, 1e-2),
]
SAMPLE_EVERY = 10
BLOCKS = 10


def mean(x):
    return sum(x) / len(x)


def block_stats(x, blocks=BLOCKS):
    """Mean and block-average standard error (same recipe as the engine)."""
    n = len(x) // blocks
    first = len(x) - n * blocks
    means = [mean(x[first + b * n:first + (b + 1) * n]) for b in range(blocks)]
    mb = mean(means)
    sd = math.sqrt(sum((m - mb) ** 2 for m in means) / (blocks - 1))
    return mean(x), sd / math.sqrt(blocks), means


def ratio_stats(a, b, blocks=BLOCKS):
    _, _, ma = block_stats(a, blocks)
    _, _, mb = block_stats(b, blocks)
    r = [x / y for x, y in zip(ma, mb)]
    mr = mean(r)
    sd = math.sqrt(sum((v - mr) ** 2 for v in r) / (blocks - 1))
    return mean(a) / mean(b), sd / math.sqrt(blocks)


def run_state(state, args, gamma_n, dt, workdir):
    mu, phi, rate = state
    tag = f"mu{mu}_phi{phi}_rate{rate:g}"
    d = os.path.join(workdir, tag)
    os.makedirs(d, exist_ok=True)
    data = os.path.join(d, "packing.data")
    summary = os.path.join(d, "ours.json")
    t0 = time.time()
    cmd = [args.shear, "--phi", str(phi), "--shear-rate", str(rate), "--mu", str(mu),
           "--restitution", str(RESTITUTION), "--contact", "hooke",
           "--particles", str(args.particles), "--strain", str(args.strain),
           "--transient", str(args.transient), "--dt", repr(dt), "--seed", str(args.seed),
           "--sample-every", str(SAMPLE_EVERY), "--blocks", str(BLOCKS), "--threads", "1",
           "--write-data", data, "--json", summary, "--csv", os.path.join(d, "ours.csv"), "--quiet"]
    subprocess.run(cmd, check=True)
    ours_wall = time.time() - t0
    meta = json.load(open(summary))
    ours = meta["results"]
    args.version = meta["metadata"]["version"]

    steps = int(math.ceil(args.strain / (rate * dt)))
    series = os.path.join(d, "lammps.txt")
    t0 = time.time()
    lcmd = args.lmp + ["-in", os.path.join(HERE, "in.shear"), "-log", os.path.join(d, "log.lammps"),
                       "-screen", "none",
                       "-var", "data", data, "-var", "kn", "1.0", "-var", "kt", repr(KT_RATIO),
                       "-var", "gn", repr(gamma_n), "-var", "mu", str(mu), "-var", "dt", repr(dt),
                       "-var", "rate", str(rate), "-var", "steps", str(steps),
                       "-var", "every", str(SAMPLE_EVERY), "-var", "out", series]
    subprocess.run(lcmd, check=True, stdout=subprocess.DEVNULL)
    lmp_wall = time.time() - t0

    p, tau, z = [], [], []
    for line in open(series):
        if line.startswith("#"):
            continue
        step, pxx, pyy, pzz, pxz, zz = (float(v) for v in line.split())
        if step * dt * rate < args.transient:
            continue
        p.append((pxx + pyy + pzz) / 3.0)
        tau.append(-pxz)   # same sign convention as granularShear: tau = -sigma_xz
        z.append(zz)
    lmp = {}
    lmp["p"] = block_stats(p)[:2]
    lmp["tau"] = block_stats(tau)[:2]
    lmp["eta"] = ratio_stats(tau, p)
    lmp["Z"] = block_stats(z)[:2]
    ours_v = {k: (ours[k]["mean"], ours[k]["stderr"]) for k in ("p", "tau", "eta", "Z")}
    return state, ours_v, lmp, ours_wall, lmp_wall


def agree(a, b):
    diff = abs(a[0] - b[0])
    tol = max(3.0 * math.hypot(a[1], b[1]), 0.03 * abs(0.5 * (a[0] + b[0])))
    return diff < tol


def fmt(v):
    return f"{v[0]:.4g} ± {v[1]:.2g}"


def binary_collision(args, gamma_n, dt):
    """Restitution of one head-on LSD collision in LAMMPS at the same dt."""
    d = os.path.join(args.work, "collision")
    os.makedirs(d, exist_ok=True)
    script = os.path.join(d, "in.collision")
    with open(script, "w") as f:
        f.write(f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 single 4.0 5.0 5.0
create_atoms 1 single 5.000000001 5.0 5.0
set type 1 diameter 1.0
set type 1 density 1.0
pair_style gran/hooke/history 1.0 {KT_RATIO!r} {gamma_n!r} 0.0 0.5 0
pair_coeff * *
neighbor 0.3 bin
timestep {dt!r}
velocity all set 0 0 0
group a id 1
group b id 2
velocity a set 0.005 0 0
velocity b set -0.005 0 0
fix 1 all nve/sphere
run 500
variable vrel equal vx[2]-vx[1]
print "VREL ${{vrel}}"
""")
    out = subprocess.run(args.lmp + ["-in", script, "-log", "none"], check=True,
                         capture_output=True, text=True).stdout
    vrel = float([l for l in out.splitlines() if l.startswith("VREL")][0].split()[1])
    return vrel / 0.01


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--particles", type=int, default=2000)
    ap.add_argument("--strain", type=float, default=10.0)
    ap.add_argument("--transient", type=float, default=3.0)
    ap.add_argument("--jobs", type=int, default=2, help="states run concurrently")
    ap.add_argument("--quick", action="store_true", help="only the gamma_hat = 1e-2 states")
    ap.add_argument("--only", help="one state as mu,phi,rate (e.g. 0.5,0.61,1e-3)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the shared initial packing")
    ap.add_argument("--shear", default=os.path.join(ROOT, "platforms", "bin", "granularShear"))
    ap.add_argument("--lmp", default="lmp", help="LAMMPS command (split on spaces)")
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "granularShear-lammps"),
                    help="scratch directory for the runs")
    ap.add_argument("--out", default=os.path.join(HERE, "results.md"))
    args = ap.parse_args()
    args.lmp = args.lmp.split()
    if not os.access(args.shear, os.X_OK):
        sys.exit(f"error: --shear {args.shear} is not an executable (build granularShear first)")
    if shutil.which(args.lmp[0]) is None:
        sys.exit(f"error: --lmp {args.lmp[0]} not found (Debian package lammps)")
    if args.particles < 200 or not (0 <= args.transient < args.strain):
        sys.exit("error: need --particles >= 200 and 0 <= --transient < --strain")

    gamma_n, dt, t_c = contact_parameters()
    states = [s for s in STATES if not args.quick or s[2] >= 1e-2]
    if args.only:
        want = tuple(float(v) for v in args.only.split(","))
        states = [s for s in STATES if s == want]
        if not states:
            sys.exit(f"error: --only {args.only} is not one of the states {STATES}")
    start = time.time()
    e_lmp = binary_collision(args, gamma_n, dt)
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_state, s, args, gamma_n, dt, args.work) for s in states]
        for k, fut in enumerate(concurrent.futures.as_completed(futures)):
            results.append(fut.result())
            el = time.time() - start
            eta = el / (k + 1) * (len(states) - k - 1)
            print(f"\r{k + 1}/{len(states)} states done, elapsed {el:.0f} s, ETA {eta:.0f} s   ",
                  end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    results.sort(key=lambda r: STATES.index(r[0]))
    wall = time.time() - start

    lines = []
    lines.append(f"# granularShear vs LAMMPS ({datetime.date.today().isoformat()})\n")
    lines.append(f"granularShear {args.version}; machine: {machine()}; LAMMPS `{' '.join(args.lmp)}` "
                 f"(gran/hooke/history, fix deform xz remap v flip yes, compute temp/deform).  ")
    lines.append(f"N = {args.particles}, strain {args.strain:g} with the first {args.transient:g} discarded, "
                 f"samples every {SAMPLE_EVERY} steps, {BLOCKS} blocks; k_n = 1, k_t = 2/7, "
                 f"gamma_n = {gamma_n:.6f} (e = {RESTITUTION}), dt = t_c/{DT_FRACTION:g} = {dt:.6f}; "
                 f"same initial packing (seed {args.seed}) for both engines. Total wall time {wall:.0f} s "
                 f"with {args.jobs} states at a time.  ")
    lines.append(f"Binary head-on collision in LAMMPS at this dt: e = {e_lmp:.5f} "
                 f"(granularShear's test ContactLaw.LinearSpringDashpotRestitution prints its own value; "
                 f"both use velocity Verlet, whose first-order error at t_c/50 makes e slightly above 0.7).  ")
    lines.append("Units d = rho_s = k_n = 1 (p d/k_n, tau d/k_n); tau = -sigma_xz. "
                 "Agreement: |difference| < max(3 combined standard errors, 3 %).\n")
    lines.append("| mu | phi | rate | p ours | p LAMMPS | tau ours | tau LAMMPS | eta ours | eta LAMMPS "
                 "| Z ours | Z LAMMPS | pass | wall ours / LAMMPS (s) |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    passed = 0
    for state, ours, lmp, wo, wl in results:
        ok = all(agree(ours[k], lmp[k]) for k in ("p", "tau", "eta", "Z"))
        passed += ok
        bad = [k for k in ("p", "tau", "eta", "Z") if not agree(ours[k], lmp[k])]
        mark = "pass" if ok else "FAIL (" + ", ".join(bad) + ")"
        lines.append(f"| {state[0]:g} | {state[1]:g} | {state[2]:g} | {fmt(ours['p'])} | {fmt(lmp['p'])} "
                     f"| {fmt(ours['tau'])} | {fmt(lmp['tau'])} | {fmt(ours['eta'])} | {fmt(lmp['eta'])} "
                     f"| {fmt(ours['Z'])} | {fmt(lmp['Z'])} | {mark} | {wo:.0f} / {wl:.0f} |")
    lines.append(f"\n{passed} of {len(results)} states agree.\n")
    publish("\n".join(lines), args.out)
    return 0 if passed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
