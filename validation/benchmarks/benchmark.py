#!/usr/bin/python3
"""Speed of granularShear against LAMMPS on the same case, in one run.

Case (issue 3): N = 2000, mu = 0.5, e = 0.7, phi = 0.58, gamma_hat = 1e-2,
dt = t_c/50, linear spring-dashpot, both engines starting from the same
packing (written by granularShear --write-data) and sampling the stress every
100 steps. Reports particle-steps per second of the shear phase for both
engines on one core (LAMMPS serial, granularShear --threads 1) and on two
(LAMMPS with 2 MPI ranks, granularShear --threads 2), the ratios, and the
machine. Runs are interleaved and repeated; the best of the repeats counts
(the machine may be shared, so only ratios within one run are meaningful).

The issue case also runs our one-thread engine pinned to CPU 0 and to CPU 1
(taskset): on a virtual machine the two CPUs need not be equally fast, and
an even two-way split can then reach at most 2 x slower/faster. It also runs
demTwoCopies (built beside granularShear): two copies of the simulation, each
stepped by its own thread of one process with a barrier every step, sharing
no data; their speed over one copy is what two threads can reach on this
machine when nothing crosses between the cores.

The two vCPUs of a virtual machine may sit on cores of one die or of two,
and the host moves them: every line of particle data the two threads share
then costs about 55-110 ns or 200-400 ns (measured here). demCoreLatency
(cache-line ping-pong) measures it before and after each two-thread run, and
the two-thread speed-up is reported per placement as well as over all runs.

A second, larger case (--large, default N = 16000, a tenth of the steps) shows
how the two-thread speed-up depends on the size: in a small box a large share
of the particles sits within a cutoff of the boundary between the threads'
slabs, and their data must cross between the cores every step.

With --per-placement K the repeats go on past --repeats (at most
--max-minutes in all) until each placement has K repeats of the issue case.

Usage: benchmark.py [--steps 20000] [--repeats 3] [--large 16000] [--out results.md]
                    [--per-placement K --max-minutes 60]
"""
import argparse
import datetime
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "lammps"))
from shearCommon import contact_parameters, machine, publish  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
LAMMPS_INPUT = os.path.join(ROOT, "validation", "lammps", "in.shear")

N, MU, E, PHI, RATE, EVERY = 2000, 0.5, 0.7, 0.58, 1e-2, 100


def ours(args, dt, threads, n, steps, work, cpu=None):
    out = os.path.join(work, f"ours{threads}-{n}.json")
    strain = steps * RATE * dt * (1 - 1e-9)
    pin = ["taskset", "-c", str(cpu)] if cpu is not None else []
    subprocess.run(pin + [args.shear, "--phi", str(PHI), "--shear-rate", str(RATE), "--mu", str(MU),
                    "--restitution", str(E), "--particles", str(n), "--dt", repr(dt),
                    "--strain", repr(strain), "--transient", "0", "--sample-every", str(EVERY),
                    "--threads", str(threads), "--seed", "1", "--json", out, "--csv", "",
                    "--quiet"], check=True)
    m = json.load(open(out))["metadata"]
    args.version = m["version"]
    return m["shear_particle_steps_per_s"], m["shear_steps"]


def two_copies(args, n, steps):
    """Two copies stepped by two threads of one process, no shared data, over one copy."""
    tool = os.path.join(os.path.dirname(args.shear), "demTwoCopies")
    out = subprocess.run([tool, "--particles", str(n), "--steps", str(steps)], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)["ratio"]


# Core-to-core latencies seen here cluster at 55-110 ns (one die) and
# 200-400 ns (two); the threshold only separates the two groups.
FAR_NS = 150.0


def core_latency(args):
    """One-way core-to-core latency between CPUs 0 and 1 in ns (None on a single CPU)."""
    if (os.cpu_count() or 1) < 2:
        return None
    tool = os.path.join(os.path.dirname(args.shear), "demCoreLatency")
    out = subprocess.run([tool], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["one_way_ns"]


def placement(before, after):
    if before is None or after is None:
        return "unknown"
    if before < FAR_NS and after < FAR_NS:
        return "one die"
    if before >= FAR_NS and after >= FAR_NS:
        return "two dies"
    return "moved"


def lammps(args, dt, gamma_n, ranks, steps, data, work):
    log = os.path.join(work, f"log{ranks}.lammps")
    cmd = (["mpirun", "--allow-run-as-root", "-np", str(ranks)] if ranks > 1 else []) + args.lmp
    cmd += ["-in", LAMMPS_INPUT, "-log", log, "-screen", "none",
            "-var", "data", data, "-var", "kn", "1.0", "-var", "kt", repr(2.0 / 7.0),
            "-var", "gn", repr(gamma_n), "-var", "mu", str(MU), "-var", "dt", repr(dt),
            "-var", "rate", str(RATE), "-var", "steps", str(steps),
            "-var", "every", str(EVERY), "-var", "out", os.path.join(work, f"series{ranks}.txt")]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    text = open(log).read()
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    seconds, steps, atoms = float(m.group(1)), int(m.group(3)), int(m.group(4))
    return steps * atoms / seconds


def packing(args, dt, n):
    """The initial packing both engines start from (LAMMPS data file)."""
    data = os.path.join(args.work, f"packing-{n}.data")
    subprocess.run([args.shear, "--phi", str(PHI), "--particles", str(n), "--mu", str(MU),
                    "--shear-rate", str(RATE), "--dt", repr(dt), "--strain", "1e-3",
                    "--transient", "0", "--write-data", data, "--json",
                    os.path.join(args.work, f"packing-{n}.json"), "--csv", "", "--quiet"], check=True)
    return data


def table(title, n, steps, rates, repeats, latencies):
    best = {k: max(v) for k, v in rates.items()}
    median = {k: statistics.median(v) for k, v in rates.items()}
    lines = [f"### {title}: N = {n}, {steps} shear steps per run\n",
             "| engine | cores | best particle-steps/s | median | steps/s (best) |",
             "|---|---|---|---|---|"]
    names = [("lmp1", "LAMMPS (serial)"), ("ours1", "granularShear --threads 1"),
             ("lmp2", "LAMMPS (mpirun -np 2)"), ("ours2", "granularShear --threads 2"),
             ("cpu0", "granularShear --threads 1, pinned to CPU 0"),
             ("cpu1", "granularShear --threads 1, pinned to CPU 1")]
    for key, name in names:
        if key in best:
            cores = 1 if key.startswith("cpu") else key[-1]
            lines.append(f"| {name} | {cores} | {best[key]:.3g} | {median[key]:.3g} | {best[key] / n:.0f} |")
    lines += ["",
              f"- ours / LAMMPS, one core: **{best['ours1'] / best['lmp1']:.2f}x** (median "
              f"{median['ours1'] / median['lmp1']:.2f}x; target >= 3)",
              f"- ours / LAMMPS, two cores: **{best['ours2'] / best['lmp2']:.2f}x**",
              f"- ours two threads / ours one thread: **{best['ours2'] / best['ours1']:.2f}x** (median "
              f"{median['ours2'] / median['ours1']:.2f}x; target >= 1.7)",
              f"- LAMMPS two ranks / one rank: {best['lmp2'] / best['lmp1']:.2f}x"]
    if latencies:
        lines += ["", "Each repeat (two-thread runs: core-to-core latency before/after, see demCoreLatency):", "",
                  "| repeat | latency ns | placement | ours 2 threads / 1 | LAMMPS 2 ranks / 1 |", "|---|---|---|---|---|"]
        groups = {}
        for r, (before, after) in enumerate(latencies):
            where = placement(before, after)
            ours_ratio = rates["ours2"][r] / rates["ours1"][r]
            lmp_ratio = rates["lmp2"][r] / rates["lmp1"][r]
            groups.setdefault(where, []).append((ours_ratio, lmp_ratio))
            lines.append(f"| {r + 1} | {before:.0f} / {after:.0f} | {where} | {ours_ratio:.2f}x | {lmp_ratio:.2f}x |")
        lines.append("")
        for where, pairs in sorted(groups.items()):
            lines.append(f"- placement '{where}' ({len(pairs)} of {repeats} repeats): ours two threads / one "
                         f"median **{statistics.median(p[0] for p in pairs):.2f}x** (target >= 1.7), LAMMPS "
                         f"{statistics.median(p[1] for p in pairs):.2f}x")
    if "twin" in median:
        lines.append(f"- two copies of this simulation, each stepped by its own thread of one process with a "
                     f"barrier every step (demTwoCopies: no data shared): {best['twin']:.2f}x one copy "
                     f"(median {median['twin']:.2f}x), the ceiling for two threads on this machine")
    if "cpu0" in median:
        slow, fast = sorted((median["cpu0"], median["cpu1"]))
        lines.append(f"- the same one-thread run on CPU 0 and on CPU 1 (medians): {median['cpu0']:.3g} and "
                     f"{median['cpu1']:.3g}; two threads that split the work evenly wait for the slower CPU, "
                     f"so they can reach at most 2 x {slow:.3g}/{fast:.3g} = **{2 * slow / fast:.2f}x**")
    return lines + [""]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=20000, help="shear steps per run")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--large", type=int, default=16000,
                    help="particles of the second case (run for steps/10); 0 = skip it")
    ap.add_argument("--shear", default=os.path.join(ROOT, "platforms", "bin", "granularShear"))
    ap.add_argument("--lmp", default="lmp")
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "granularShear-benchmark"),
                    help="scratch directory for the runs")
    ap.add_argument("--out", default=os.path.join(HERE, "results.md"))
    ap.add_argument("--per-placement", type=int, default=0,
                    help="repeat until both placements (one die, two dies) have this many repeats")
    ap.add_argument("--max-minutes", type=float, default=60.0,
                    help="time limit for the extra repeats of --per-placement")
    args = ap.parse_args()
    args.lmp = args.lmp.split()
    if args.steps < 1000 or args.repeats < 1:
        sys.exit("error: --steps must be >= 1000 and --repeats >= 1")
    if args.per_placement < 0 or args.max_minutes <= 0:
        sys.exit("error: --per-placement must be >= 0 and --max-minutes > 0")
    if args.large and args.large < N:
        sys.exit(f"error: --large must be 0 or >= {N}")
    if not os.access(args.shear, os.X_OK):
        sys.exit(f"error: --shear {args.shear} is not executable (build granularShear first)")
    for tool in (args.lmp[0], "mpirun"):
        if shutil.which(tool) is None:
            sys.exit(f"error: {tool} not found")
    os.makedirs(args.work, exist_ok=True)
    gamma_n, dt, _ = contact_parameters(E)

    cases = [("Issue case", N, args.steps)]
    if args.large:
        cases.append(("Larger box", args.large, max(1000, args.steps // 10)))
    data = {n: packing(args, dt, n) for _, n, _ in cases}
    pinned = shutil.which("taskset") is not None and (os.cpu_count() or 1) >= 2
    keys = ("ours1", "lmp1", "ours2", "lmp2")
    extra = (("cpu0", "cpu1") if pinned else ()) + ("twin",)
    rates = {n: {k: [] for k in keys + (extra if n == N else ())} for _, n, _ in cases}
    latencies = {n: [] for _, n, _ in cases}  # (before, after) the two-thread run of each repeat
    start = time.time()
    per_repeat = sum(len(r) for r in rates.values())
    runs = args.repeats * per_repeat
    done = 0

    def more_repeats(r):
        if r < args.repeats:
            return True
        if args.per_placement == 0 or time.time() - start > 60 * args.max_minutes:
            return False
        seen = [placement(b, a) for b, a in latencies[N]]
        return min(seen.count("one die"), seen.count("two dies")) < args.per_placement

    # Interleaved: every repeat runs every engine once, so a noisy minute hits all alike.
    r = 0
    while more_repeats(r):
        r += 1
        runs = max(runs, r * per_repeat)
        for _, n, steps in cases:
            for key in rates[n]:
                if key == "twin":
                    rate = two_copies(args, n, steps // 2)
                elif key.startswith("cpu"):
                    rate = ours(args, dt, 1, n, steps, args.work, cpu=int(key[-1]))[0]
                elif key == "ours2":
                    before = core_latency(args)
                    rate = ours(args, dt, 2, n, steps, args.work)[0]
                    latencies[n].append((before, core_latency(args)))
                elif key.startswith("ours"):
                    rate = ours(args, dt, int(key[-1]), n, steps, args.work)[0]
                else:
                    rate = lammps(args, dt, gamma_n, int(key[-1]), steps, data[n], args.work)
                rates[n][key].append(rate)
                done += 1
                el = time.time() - start
                print(f"\r{done}/{runs} runs (repeat {r}), elapsed {el:.0f} s, "
                      f"ETA {el / done * (runs - done):.0f} s   ", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)

    lines = [f"# granularShear vs LAMMPS speed ({datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC)\n",
             f"granularShear {args.version}; machine: {machine()}.  ",
             f"Case: mu = {MU}, e = {E}, phi = {PHI}, gamma_hat = {RATE:g}, dt = t_c/50 = {dt:.6f}, "
             f"LSD, both engines from the same packing, stress sampled every {EVERY} steps; "
             f"{r} interleaved repeats (best and median).\n"]
    for title, n, steps in cases:
        lines += table(title, n, steps, rates[n], r,
                       latencies[n] if all(b is not None for b, _ in latencies[n]) else [])
    publish("\n".join(lines), args.out)


if __name__ == "__main__":
    main()
