#!/usr/bin/python3
"""Steady DEM chutes of thin and thick layers (validation/nonLocal/thinLayers; called by ./run).

granularChute at the chain's contact law and options (validation/demToContinuum/chute: Hooke,
mu = 0.5, e = 0.88313, packing base, 10 x 10 d box, one thread), at the heights and angles below,
from just above the DEM's h_stop (../dem/hstop.csv brackets) to 26 deg. Each run writes dem/<name>.json,
-p.csv (profiles) under temporary names, renamed when it ends: an interrupted
campaign resumes with the runs not yet there. --jobs N runs N at once (nice 10); progress with an
ETA on stderr. Each run's cost is the engine's own wall time in its summary (metadata.wall_time_s): the
children's CPU of this process would mix the runs that end while another runs.
"""

import argparse
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
BIN = os.path.join(root, "platforms", "bin")

# (nominal h [d], theta [deg], run length [sqrt(d/g)], seed[, box length = width [d], 10 if absent]): the
# chain's run lengths (200 at 10 d, 300 at 20 d); heights the chain has not (6, 15, 30 d) and the 10 d layer
# closer to its h_stop.
# Replicas of two chain states: another seed (base and initial gas), and the chain's 20 d layer at 22 deg
# run half as long (150: the chain's run until it was found still accelerating): the DEM's own spread of u_s.
STATES = [(6, 24, 200, 1), (6, 25, 200, 1), (6, 26, 200, 1),
          (10, 22.5, 200, 1), (10, 23, 200, 1),
          (15, 22, 300, 1), (15, 23, 300, 1), (15, 24, 300, 1), (15, 25, 300, 1),
          (30, 21, 300, 1), (30, 22, 300, 1), (30, 23, 300, 1),
          (10, 24, 200, 2), (20, 22, 150, 1), (20, 22, 300, 2),
          # the thinnest layers, the models' worst: two more seeds and a box of 20 x 20 d (4 x the grains)
          (6, 24, 200, 2), (6, 24, 200, 3), (6, 24, 200, 1, 20),
          (6, 25, 200, 2), (6, 25, 200, 3), (6, 25, 200, 1, 20),
          (6, 26, 200, 2), (6, 26, 200, 3), (6, 26, 200, 1, 20),
          # the chain's eight states, three seeds each: the DEM's own spread where the 5 % goal is judged
          (10, 24, 200, 3), (10, 25, 200, 2), (10, 25, 200, 3), (10, 26, 200, 2), (10, 26, 200, 3),
          (20, 21, 300, 2), (20, 21, 300, 3), (20, 22, 300, 3), (20, 23, 300, 2), (20, 23, 300, 3),
          (20, 24, 400, 2), (20, 24, 400, 3), (20, 25, 400, 2), (20, 25, 400, 3),
          # and all of them in the 20 x 20 d box: does the 10 d box set u_s where the layer is as thick or thicker?
          (10, 25, 200, 1, 20), (20, 23, 300, 1, 20), (10, 24, 200, 1, 20), (10, 26, 200, 1, 20),
          (20, 21, 300, 1, 20), (20, 22, 300, 1, 20), (20, 24, 400, 1, 20), (20, 25, 400, 1, 20)]


def name(h, a, t, seed=1, box=10):
    return f"h{h:g}a{a:g}t{t:g}" + ("" if seed == 1 else f"s{seed}") + ("" if box == 10 else f"L{box:g}")


def fields(state):
    """(h, theta, run length, seed, box): a state of STATES with its box (10 d if absent)."""
    return (tuple(state) + (10,))[:5]


def estimate(state):
    """CPU seconds of a state's run, from the chain's runs (about 0.05 s per d of height and time unit in the
    10 x 10 d box, one thread; in proportion to the box's area)."""
    h, _, t, _, box = fields(state)
    return 0.05 * h * t * (box / 10) ** 2


def run_one(state, outDir):
    h, a, t, seed, box = fields(state)
    base = os.path.join(outDir, name(*state))
    if os.path.exists(base + ".json"):
        return
    tmp = base + ".part"
    command = ["nice", "-n", "10", os.path.join(BIN, "granularChute"), "--angle", a, "--height", h, "--time", t,
               "--seed", seed, "--length", box, "--width", box, "--threads", 1, "--quiet", "--json", tmp + ".json", "--csv", "", "--profiles", tmp + "-p.csv"]
    with open(base + ".log", "w") as log:
        status = subprocess.run([str(c) for c in command], stdout=log, stderr=subprocess.STDOUT).returncode
    if status != 0:
        raise RuntimeError(f"{' '.join(map(str, command))} failed ({status}); log {base}.log")
    # the summary last: its presence marks a finished run
    os.replace(tmp + "-p.csv", base + "-p.csv")
    os.replace(tmp + ".json", base + ".json")
    os.remove(base + ".log")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--jobs", type=int, default=2, help="runs at once, [1, 16] (default 2)")
    parser.add_argument("--plan", action="store_true", help="list the runs and their estimated CPU, run nothing")
    args = parser.parse_args()
    if not 1 <= args.jobs <= 16:
        raise SystemExit(f"--jobs: {args.jobs} is outside [1, 16]")
    outDir = os.path.join(here, "dem")
    os.makedirs(outDir, exist_ok=True)
    todo = [s for s in STATES if not os.path.exists(os.path.join(outDir, name(*s) + ".json"))]
    total = sum(estimate(s) for s in todo)
    print(f"dem: {len(todo)} of {len(STATES)} runs to do, about {total:.0f} s of CPU", file=sys.stderr)
    if args.plan:
        for s in todo:
            print(f"  {name(*s)}: ~{estimate(s):.0f} s", file=sys.stderr)
        return
    began, done = time.time(), [0.0]

    def task(s):
        run_one(s, outDir)
        wall = json.load(open(os.path.join(outDir, name(*s) + ".json")))["metadata"]["wall_time_s"]
        done[0] += estimate(s)
        elapsed = time.time() - began
        eta = elapsed * (total - done[0]) / done[0] if done[0] else float("nan")
        print(f"dem: {name(*s)} done ({wall:.0f} s of engine wall time); {done[0] / total:.0%} of the estimate, "
              f"elapsed {elapsed:.0f} s, ETA {eta:.0f} s", file=sys.stderr, flush=True)

    # the longest first, so that the two queues end together
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for f in [pool.submit(task, s) for s in sorted(todo, key=lambda s: -estimate(s))]:
            f.result()


if __name__ == "__main__":
    main()
