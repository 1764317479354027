#!/usr/bin/python3
"""Stop/flow brackets of h_stop(theta) from granularChute at the chain's contact
law (Silbert's Hooke contact, mu = 0.5, e = 0.88313, k_t = 2/7 k_n, K = 2e5,
the packing base of seed 1, 10 x 10 d box); called by ./run.

Protocol: a flowing layer whose angle is lowered (Silbert et al., PRE 64,
051302, 2001). For a trial (theta, h): a layer of nominal height h is poured
at theta + LOWERING and flows there for PREP_TIME; its final state (positions
and velocities) is continued at theta. It 'stops' if the kinetic energy per
mobile sphere stays below REST_ENERGY for REST_TIME (granularChute
--stop-at-rest) within MAX_TIME; it 'flows' if it is clearly flowing after
TRIAL_TIME (the last 50 sqrt(d/g) average at least FLOW_ENERGY and at least
FLOW_RATIO of the 50 before) or has not come to rest by MAX_TIME (a trial that
is neither after TRIAL_TIME is run again to MAX_TIME: the engine is
deterministic, so that is one long run). A layer that already comes to rest at
theta + LOWERING stops at theta too (h_stop falls with theta): it is recorded
as stopped in the preparation and not continued.

--from-rest THETA_REST or --raise DELTA: the other protocol, a layer at rest
whose angle is raised (h_start): the layer is poured at THETA_REST (below every
angle where a layer flows) or at theta - DELTA and settles until at rest
(within --prep-time, else an error: at theta - DELTA a layer thicker than
h_stop there flows, so DELTA bounds the heights it can test); its state is
continued at theta with the same verdicts (a layer that never starts 'stops'
after --rest-time). Its table, protocol and runs are kept apart (--table
dem/hstart.csv or dem/hraise-<theta>.csv, protocol-<table>.json; run names
r<theta>h<h>). --box L: the same in an L x L d box (dem/hstop-box<L>.csv).

Bisection in h at each angle on a log grid h_k = HMIN (HMAX/HMIN)^(k/GRID),
k = 0..GRID, started from the middle: the bracket closes on two neighbours of
the grid (a ratio (HMAX/HMIN)^(1/GRID)) or on an end (h_stop < HMIN or >
HMAX). Every trial's verdict is written to the CSV as it finishes (atomically:
temporary file and rename); a rerun reads it back and goes on with the next
trial (an interrupted trial is rerun from its preparation, which is kept if
complete). One thread per engine; --jobs N runs N angles at once.
"""

import argparse
import csv
import json
import math
import os
import sys
import threading
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, os.path.join(root, "validation", "demToContinuum"))
from common import run  # noqa: E402

FIELDS = ["angle", "height", "verdict", "stopped_in", "at_rest_from", "ended_at", "extended", "energy_end",
          "energy_ratio", "mass_height", "bulk_phi", "surface_velocity", "cpu_prep_s", "cpu_trial_s", "run"]


def grid(hmin, hmax, n):
    return [round(hmin * (hmax / hmin) ** (k / n), 2) for k in range(n + 1)]


def read_table(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def write_table(path, rows):
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)


def bracket(rows, angle, heights):
    """(k_stop, k_flow): grid indices of the highest stopping and lowest flowing
    height tried at this angle (-1 and len(heights): none yet)."""
    kStop, kFlow = -1, len(heights)
    for r in rows:
        if float(r["angle"]) != angle:
            continue
        k = heights.index(float(r["height"]))
        if r["verdict"] == "stops":
            kStop = max(kStop, k)
        else:
            kFlow = min(kFlow, k)
    return kStop, kFlow


def next_height(rows, angle, heights, prior=None):
    """The next height to try at this angle (None: the bracket is closed). Without a prior bracket, bisection
    from the grid's middle; with one ((k_stop, k_flow) of another table, e.g. the 10 d box's), its stopping
    end first, then its flowing end, and from there one grid step at a time outwards until the outcome
    changes: a bracket that the box (or a protocol) moves by a step or two costs two or three trials."""
    kStop, kFlow = bracket(rows, angle, heights)
    if kFlow - kStop <= 1:
        return None
    if kStop > kFlow:
        raise RuntimeError(f"theta = {angle}: a layer stops above one that flows (not monotonic in h); "
                           "see the CSV")
    if prior is not None and (kStop < 0 or kFlow >= len(heights)):
        pStop, pFlow = prior
        if kStop < 0 and kFlow >= len(heights):
            k = pStop if pStop >= 0 else pFlow
        elif kStop < 0:
            k = min(kFlow - 1, pStop) if pStop >= 0 else kFlow - 1
        else:
            k = max(kStop + 1, pFlow) if pFlow < len(heights) else kStop + 1
        return heights[k]  # in the grid: the bracket is open, so a neighbour of a tried end is untried
    return heights[(kStop + kFlow) // 2]


def energy_series(path):
    t, e = [], []
    with open(path) as f:
        for r in csv.DictReader(f):
            t.append(float(r["time"]))
            e.append(float(r["kinetic_energy"]))
    return t, e


def window_mean(t, e, start, end):
    values = [x for s, x in zip(t, e) if start <= s < end]
    return sum(values) / len(values) if values else float("nan")


def decimated(t, e, step=1.0):
    """One sample per `step` of time (the committed energy trace)."""
    out, next_t = [], 0.0
    for s, x in zip(t, e):
        if s >= next_t:
            out.append((s, x))
            next_t = s + step
    return out


def chute(binDir, args, base, *options):
    """granularChute with the rest test, its files base.*; the CPU seconds go to base.cpu."""
    command = [os.path.join(binDir, "granularChute"), "--quiet", "--threads", "1",
               "--stop-at-rest", args.rest_energy, "--rest-time", args.rest_time] + list(options)
    cpu = run(command, log=base + ".log")
    with open(base + ".cpu.tmp", "w") as f:
        f.write(f"{cpu:.2f}\n")
    os.replace(base + ".cpu.tmp", base + ".cpu")


def finished(summary):
    """A run's summary exists and the run was not interrupted (the engine marks an interrupted run's
    summary incomplete)."""
    return os.path.exists(summary) and json.load(open(summary))["metadata"].get("complete", True)


def cpu_of(base):
    return float(open(base + ".cpu").read()) if os.path.exists(base + ".cpu") else 0.0


def flow_is_clear(t, e, args):
    """A sustained flow: the mean kinetic energy of the last 50 sqrt(d/g) at least flow_energy and at
    least flow_ratio times that of the 50 before (not dying away)."""
    end = t[-1]
    last, before = window_mean(t, e, end - 50, end + 1), window_mean(t, e, end - 100, end - 50)
    return last >= args.flow_energy and last >= args.flow_ratio * before, last, before


def trial(binDir, work, committed, angle, height, args):
    """Runs what is missing of the trial (angle, height) and returns its row, derived from its files."""
    atRest = bool(args.from_rest or args.raise_by)
    name = f"{'r' if atRest else 'a'}{angle:g}h{height:g}"
    folder = os.path.join(work, name)
    os.makedirs(folder, exist_ok=True)
    prep, out = os.path.join(folder, "prep"), os.path.join(folder, "trial")
    if not finished(prep + ".json"):
        prepAngle = args.from_rest or (angle - args.raise_by if args.raise_by else angle + args.lowering)
        box = ["--length", args.box, "--width", args.box] if args.box != 10.0 else []
        chute(binDir, args, prep, "--angle", prepAngle, "--height", height, *box,
              "--time", args.prep_time, "--steady-window", args.prep_time / 4,
              "--csv", prep + ".csv", "--profiles", "", "--json", prep + ".json",
              "--write-final-data", prep + ".data")
    prepJson = json.load(open(prep + ".json"))
    row = {"angle": angle, "height": height, "run": name, "cpu_prep_s": f"{cpu_of(prep):.1f}", "cpu_trial_s": "0",
           "extended": ""}
    if atRest and not prepJson["results"]["at_rest"]:
        raise RuntimeError(f"{name}: the layer poured at {prepJson['input']['angle']:g} deg is not at rest after "
                           f"--prep-time {args.prep_time:g}: lower the angle (--from-rest, --raise) or lengthen "
                           "--prep-time")
    if prepJson["results"]["at_rest"] and not atRest:
        result, series = prepJson, prep + ".csv"
        row.update(verdict="stops", stopped_in="preparation")
    else:
        def run_trial(duration):
            chute(binDir, args, out, "--angle", angle, "--read-data", prep + ".data",
                  "--time", duration, "--steady-window", args.rest_time,
                  "--csv", out + ".csv", "--profiles", out + "-profiles.csv", "--json", out + ".json")

        if not finished(out + ".json"):
            run_trial(args.trial_time)
        result = json.load(open(out + ".json"))
        t, e = energy_series(out + ".csv")
        cpu = cpu_of(out)
        if not result["results"]["at_rest"] and not flow_is_clear(t, e, args)[0] \
                and result["input"]["time"] < args.max_time:
            # Not at rest and not clearly flowing: the same trial, longer (the engine is deterministic, so
            # its first trial_time is the run above again).
            run_trial(args.max_time)
            cpu += cpu_of(out)
            with open(out + ".cpu", "w") as f:
                f.write(f"{cpu:.2f}\n")
            result = json.load(open(out + ".json"))
        if result["input"]["time"] > args.trial_time:
            row["extended"] = f"{result['input']['time']:g}"
        series = out + ".csv"
        row["cpu_trial_s"] = f"{cpu_of(out):.1f}"
        row.update(verdict="stops" if result["results"]["at_rest"] else "flows",
                   stopped_in="trial" if result["results"]["at_rest"] else "")
    t, e = energy_series(series)
    _, last, before = flow_is_clear(t, e, args)
    r = result["results"]
    row.update(at_rest_from=f"{r['at_rest_from']:.2f}" if r["at_rest"] else "", ended_at=f"{t[-1]:.2f}",
               energy_end=f"{last:.4g}", energy_ratio=f"{last / before:.3g}" if before > 0 else "",
               mass_height=f"{r['height']:.3f}", bulk_phi=f"{r['bulk_phi']:.4f}",
               surface_velocity=f"{r['surface_velocity']:.4g}" if row["verdict"] == "flows" else "")
    # What is kept in the repository: the summaries and the energy traces (one sample per sqrt(d/g)).
    os.makedirs(committed, exist_ok=True)
    with open(os.path.join(committed, name + ".json.tmp"), "w") as f:
        json.dump({"preparation": prepJson, "trial": None if row["stopped_in"] == "preparation" else result}, f,
                  indent=1)
    os.replace(os.path.join(committed, name + ".json.tmp"), os.path.join(committed, name + ".json"))
    prepTrace = decimated(*energy_series(prep + ".csv"))
    trialTrace = decimated(t, e) if row["stopped_in"] != "preparation" else []
    with open(os.path.join(committed, name + "-energy.csv.tmp"), "w") as f:
        f.write("phase,time,kinetic_energy\n")
        for phase, trace in (("preparation", prepTrace), ("trial", trialTrace)):
            for s, x in trace:
                f.write(f"{phase},{s:.3f},{x:.6g}\n")
    os.replace(os.path.join(committed, name + "-energy.csv.tmp"), os.path.join(committed, name + "-energy.csv"))
    return row


def estimate(height, args):
    """CPU seconds of a trial that flows (the worst case), from the measured cost
    of ~0.05 s per sqrt(d/g) per d of height (10 x 10 d box, one thread, this machine; times the box's area)."""
    return args.cost * height * (args.prep_time + args.trial_time) * (args.box / 10.0) ** 2


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--angles", default="26,25,24,23,22.5,22,21,20.5", help="degrees, comma separated")
    p.add_argument("--hmin", type=float, default=4.0)
    p.add_argument("--hmax", type=float, default=40.0)
    p.add_argument("--grid", type=int, default=16, help="log grid intervals between hmin and hmax")
    p.add_argument("--lowering", type=float, default=2.0, help="degrees: preparation at theta + this")
    p.add_argument("--from-rest", type=float, default=0.0,
                   help="degrees, (0, min(--angles)): the layer-at-rest protocol (h_start), poured at this angle "
                        "and settled at rest before it is raised to theta; 0: the lowering protocol (h_stop)")
    p.add_argument("--box", type=float, default=10.0,
                   help="box length and width along and across the flow in d, [4, 100] (default 10: the chain's)")
    p.add_argument("--raise", dest="raise_by", type=float, default=0.0,
                   help="degrees, (0, 10]: the layer-at-rest protocol poured at theta - this (instead of --from-rest)")
    p.add_argument("--prep-time", type=float, default=40.0)
    p.add_argument("--trial-time", type=float, default=200.0)
    p.add_argument("--max-time", type=float, default=600.0,
                   help="a trial neither at rest nor clearly flowing after --trial-time runs to this")
    p.add_argument("--flow-energy", type=float, default=0.05,
                   help="m g d per sphere: clearly flowing if the last 50 sqrt(d/g) average at least this ...")
    p.add_argument("--flow-ratio", type=float, default=0.8, help="... and at least this times the 50 before")
    p.add_argument("--rest-energy", type=float, default=1e-5, help="m g d per mobile sphere")
    p.add_argument("--rest-time", type=float, default=10.0)
    p.add_argument("--cost", type=float, default=0.05, help="CPU s per sqrt(d/g) per d of height (ETA)")
    p.add_argument("--table", default=os.path.join(here, "dem", "hstop.csv"))
    p.add_argument("--runs", default=os.path.join(here, "dem", "runs"), help="committed summaries and traces")
    p.add_argument("--work", default=os.path.join(here, "output", "hstop"), help="run folders (not committed)")
    p.add_argument("--bin", default=os.path.join(root, "platforms", "bin"))
    p.add_argument("--prior", help="a table on the same grid (e.g. dem/hstop.csv): start each angle at its "
                                   "bracket and walk outwards (next_height)")
    p.add_argument("--jobs", type=int, default=1, help="angles at once, [1, 8] (one engine and thread each)")
    p.add_argument("--plan", action="store_true", help="print the worst-case plan and stop")
    args = p.parse_args()
    for name, value, lower in (("--hmin", args.hmin, 1.0), ("--prep-time", args.prep_time, 0.0),
                               ("--trial-time", args.trial_time, 0.0), ("--rest-energy", args.rest_energy, 0.0)):
        if not value > lower:
            p.error(f"{name} must be > {lower} (got {value})")
    if not args.hmax > args.hmin:
        p.error(f"--hmax must be > --hmin (got {args.hmax})")
    if not 2 <= args.grid <= 64:
        p.error(f"--grid must be in [2, 64] (got {args.grid})")
    angles = [float(a) for a in args.angles.split(",")]
    if args.from_rest and not 0 < args.from_rest < min(angles):
        p.error(f"--from-rest must be in (0, {min(angles):g}) deg, below every angle tried (got {args.from_rest})")
    if args.raise_by and not 0 < args.raise_by <= 10:
        p.error(f"--raise must be in (0, 10] deg (got {args.raise_by})")
    if not 1 <= args.jobs <= 8:
        p.error(f"--jobs must be in [1, 8] (got {args.jobs})")
    if args.prior and not os.path.exists(args.prior):
        p.error(f"--prior {args.prior}: no such table")
    if not 4 <= args.box <= 100:
        p.error(f"--box must be in [4, 100] d (got {args.box})")
    if args.raise_by and args.from_rest:
        p.error("--raise and --from-rest are two protocols: give one")
    heights = grid(args.hmin, args.hmax, args.grid)
    steps = math.ceil(math.log2(args.grid + 2))
    if args.plan:
        worst = sum(estimate(heights[len(heights) // 2], args) for _ in range(steps)) * len(angles)
        print(f"{len(angles)} angles x <= {steps} trials, heights {heights[0]}..{heights[-1]} d "
              f"(grid ratio {heights[1] / heights[0]:.3f}); a trial that flows at the middle height costs "
              f"~{estimate(heights[len(heights) // 2], args):.0f} s CPU; worst case ~{worst / 3600:.1f} h CPU "
              f"(stopped layers end early)")
        return

    os.makedirs(os.path.dirname(args.table), exist_ok=True)
    os.makedirs(args.work, exist_ok=True)
    rows = read_table(args.table)
    # The protocol goes with the table; a table is only ever continued with the protocol it was made with.
    protocol = dict(lowering=args.lowering, prep_time=args.prep_time, trial_time=args.trial_time,
                    max_time=args.max_time, flow_energy=args.flow_energy, flow_ratio=args.flow_ratio,
                    rest_energy=args.rest_energy, rest_time=args.rest_time, hmin=args.hmin, hmax=args.hmax,
                    grid=args.grid)
    if args.box != 10.0:
        protocol.update(box=args.box)
    if args.from_rest:
        protocol.update(from_rest=args.from_rest)
    if args.raise_by:
        protocol.update(raise_by=args.raise_by)
    if args.from_rest or args.raise_by:
        del protocol["lowering"]
    stem = os.path.splitext(os.path.basename(args.table))[0]
    protocolPath = os.path.join(os.path.dirname(args.table),
                                "protocol.json" if stem == "hstop" else f"protocol-{stem}.json")
    if rows and os.path.exists(protocolPath):
        old = json.load(open(protocolPath))
        if old != protocol:
            sys.exit(f"hstop: {args.table} was made with {old}, not {protocol}: use another --table")
    with open(protocolPath + ".tmp", "w") as f:
        json.dump(protocol, f, indent=1)
    os.replace(protocolPath + ".tmp", protocolPath)
    # Every row again from its files (nothing reruns that is complete): the verdicts follow this code.
    for i, r in enumerate(rows):
        print(f"[{time.strftime('%H:%M:%S')}] checking trial {i + 1}/{len(rows)}: theta = {r['angle']}, "
              f"h = {r['height']} d", file=sys.stderr, flush=True)
        rows[i] = trial(args.bin, args.work, args.runs, float(r["angle"]), float(r["height"]), args)
        write_table(args.table, rows)
    priors = {}
    if args.prior:
        priorRows = read_table(args.prior)
        for a in angles:
            try:
                kStop, kFlow = bracket(priorRows, a, heights)
            except ValueError:
                sys.exit(f"hstop: --prior {args.prior} has heights at {a:g} deg that are not on this grid "
                         f"({heights[0]}..{heights[-1]} d, {args.grid} intervals): give the prior's --hmin, "
                         "--hmax and --grid")
            if kStop >= 0 or kFlow < len(heights):  # an angle the prior has not tried starts in the middle
                priors[a] = (kStop, kFlow)
    start, spent = time.time(), [0.0]
    lock = threading.Condition()
    running, failed = set(), {}

    def pending():
        """(angle, next height) of every angle not closed and not running now."""
        out = [(a, next_height(rows, a, heights, priors.get(a))) for a in angles
               if a not in running and a not in failed]
        return [(a, h) for a, h in out if h is not None]

    def worker():
        while True:
            with lock:
                while True:
                    todo = pending()
                    if todo or not running:
                        break
                    lock.wait()  # every angle left is running: wait for one to end
                if not todo:
                    return
                angle, height = todo[0]
                running.add(angle)
                # ETA: the remaining trials' worst-case cost (each angle's next height, times the bisection
                # steps left there), the running trials' included.
                left = sum(estimate(h, args) * max(1, math.ceil(math.log2(max(kF - kS, 2))))
                           for a, h in todo for kS, kF in [bracket(rows, a, heights)])
                print(f"[{time.strftime('%H:%M:%S')}] theta = {angle:g}, h = {height:g} d: "
                      f"{len(rows)} trials done, {spent[0]:.0f} s CPU this call, worst-case ETA "
                      f"{left / 60 / args.jobs:.0f} min wall ({args.jobs} at once)", file=sys.stderr, flush=True)
            row = None
            try:
                row = trial(args.bin, args.work, args.runs, angle, height, args)
            except Exception as error:  # the other angles go on; the call fails at the end
                failed[angle] = error
            finally:
                with lock:
                    if row is not None:
                        rows.append(row)
                        write_table(args.table, rows)
                        spent[0] += float(row["cpu_prep_s"]) + float(row["cpu_trial_s"])
                        print(f"    theta = {angle:g}, h = {height:g} d: {row['verdict']}" +
                              (f" (at rest from t = {row['at_rest_from']} in the {row['stopped_in']})"
                               if row["verdict"] == "stops" else
                               f" (KE at the end {row['energy_end']}, last/previous 50: {row['energy_ratio']})") +
                              f", {float(row['cpu_prep_s']) + float(row['cpu_trial_s']):.0f} s CPU",
                              file=sys.stderr, flush=True)
                    running.discard(angle)
                    lock.notify_all()

    threads = [threading.Thread(target=worker) for _ in range(args.jobs)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for angle, error in failed.items():
        print(f"hstop: theta = {angle:g} failed: {error}", file=sys.stderr)
    if failed:
        sys.exit(1)
    print(f"done: {len(rows)} trials in {args.table} ({(time.time() - start) / 60:.0f} min wall this call)",
          file=sys.stderr)


if __name__ == "__main__":
    main()
