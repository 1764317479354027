#!/usr/bin/python3
"""The deposit of a finite mass released on a rough slope, in the DEM (granularChute at the
chain's contact law); called by ./run.

Protocol (Pouliquen & Forterre, JFM 453, 133, 2002, in a periodic DEM box): a layer of nominal
height H is poured and settled at theta = 0 in a 10 x W d box (the packing base of seed 1); its
final state is tiled along x into a block of length L0 at rest on a base tiled over a box of
length BOX (periodic in x and y, long enough that the spreading mass never meets its own tail),
and released at theta. The run ends when the kinetic energy per mobile sphere has stayed below
REST_ENERGY for REST_TIME (granularChute --stop-at-rest) or at MAX_TIME. The deposit: the mass
height h(x) = (sphere volume in an x-bin) / (bin x W x phi), phi the solid fraction of the
deposit's interior (more than 1 d from the base and the surface where h(x) > 0.6 max); its
thickness is the mean of h(x) over the middle third of the deposit's extent (where h(x) > 0.5 d)
and, as a second measure, the largest 10 d running mean of h(x).

Every step's output is kept (the tile, the released block, the run's files); a rerun skips what
is complete. One engine, one thread.
"""

import argparse
import csv
import json
import math
import os
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.join(root, "validation", "demToContinuum"))
sys.path.insert(0, os.path.join(root, "tutorials", "tools"))
from common import run, write_json  # noqa: E402
import depositThickness  # noqa: E402

SPHERE = math.pi / 6  # volume of a sphere of diameter 1 (engine units d = 1)


def read_data(path):
    """Box (xhi, yhi, zhi) and the atoms [id, type, diameter, density, x, y, z] of a LAMMPS data file
    written by the engine (velocities are not needed: every block starts at rest)."""
    lines = open(path).read().split("\n")
    box, atoms, section = {}, [], None
    for line in lines:
        words = line.split()
        if len(words) == 4 and words[2].endswith("lo"):
            box[words[2][0]] = float(words[1])
        elif line.startswith("Atoms"):
            section = "atoms"
        elif line.startswith("Velocities"):
            break
        elif section == "atoms" and len(words) == 7:
            atoms.append([int(words[0]), int(words[1])] + [float(w) for w in words[2:]])
    return box, atoms


def read_velocities(path):
    """{atom id: (vx, vy, vz)} of the Velocities section of a data file written by the engine."""
    velocities, section = {}, False
    for line in open(path):
        if line.startswith("Velocities"):
            section = True
            continue
        words = line.split()
        if section and len(words) >= 4:
            velocities[int(words[0])] = tuple(float(w) for w in words[1:4])
    return velocities


def motion_of(box, atoms, velocities, deposit):
    """Where the remaining kinetic energy is: the mobile spheres faster than 0.01 sqrt(g d), those of
    them inside the deposit (its covered x-bins, as deposit_profile measures it) and the fastest there."""
    mobile = [a for a in atoms if a[1] == 1]
    speed = {a[0]: sum(v * v for v in velocities.get(a[0], (0, 0, 0))) ** 0.5 for a in mobile}
    width = deposit["bin_width"]
    bin_of, order, volume = x_bins(box, mobile, width)
    m = depositThickness.thickness_measures([v / (width * box["y"] * deposit["phi_interior"]) for v in volume],
                                            width, 1.0)
    covered = set(order[m["first"]:m["last"] + 1])
    inside = [a for a in mobile if bin_of(a) in covered]
    fast = [a for a in mobile if speed[a[0]] > 0.01]
    fast_inside = [a for a in inside if speed[a[0]] > 0.01]
    energy = sum(0.5 * speed[a[0]] ** 2 for a in mobile)
    energy_inside = sum(0.5 * speed[a[0]] ** 2 for a in inside)
    return {"spheres_faster_than_0.01": len(fast), "of_them_in_the_deposit": len(fast_inside),
            "max_speed_in_the_deposit": max((speed[a[0]] for a in inside), default=0.0),
            "median_speed_in_the_deposit": sorted(speed[a[0]] for a in inside)[len(inside) // 2] if inside else 0.0,
            "kinetic_energy_share_outside_the_deposit": 1 - energy_inside / energy if energy > 0 else 0.0}


def x_bins(box, mobile, bin_width):
    """The x-bins of the periodic box: a sphere's bin (bin_of), the bins in the deposit's unwrapped
    order (the periodic axis cut in the middle of its longest empty run, so the deposit is one piece)
    and the mobile spheres' volume in each bin in that order."""
    lx = box["x"]
    nbins = int(round(lx / bin_width))

    def bin_of(a):
        return int((a[4] % lx) / bin_width) % nbins
    counts = [0] * nbins
    for a in mobile:
        counts[bin_of(a)] += 1
    empty = [c == 0 for c in counts]
    best, start, length = (0, 0), None, 0
    for i in range(2 * nbins):
        if empty[i % nbins]:
            start = i if length == 0 else start
            length += 1
            if length > best[0] and length <= nbins:
                best = (length, start)
        else:
            length = 0
    shift = (best[1] + best[0] // 2) % nbins if best[0] else 0
    order = [(shift + i) % nbins for i in range(nbins)]
    return bin_of, order, [counts[k] * SPHERE for k in order]


def decimate(path, interval=1.0):
    """Keep one row of the energy series per interval (sqrt(d/g)) and the last: the file kept in git."""
    with open(path) as f:
        rows = list(csv.reader(f))
    kept, last = rows[:1], -math.inf
    for i, row in enumerate(rows[1:], 1):
        if float(row[0]) - last >= interval or i == len(rows) - 1:
            kept.append(row)
            last = float(row[0])
    with open(path + ".tmp", "w", newline="") as f:
        csv.writer(f).writerows(kept)
    os.replace(path + ".tmp", path)


def write_block(path, tile_box, tile_atoms, box_length, block_start, block_length):
    """The base of the tile repeated over box_length and its mobile spheres over
    [block_start, block_start + block_length), at rest, as a data file for --read-data."""
    lx = tile_box["x"]
    if abs(box_length / lx - round(box_length / lx)) > 1e-9 or abs(block_length / lx - round(block_length / lx)) > 1e-9:
        raise SystemExit(f"--box-length and --block-length must be multiples of the tile's length {lx:g} d")
    rows = []
    for copy in range(round(box_length / lx)):
        rows += [(2, a[2], a[3], a[4] + copy * lx, a[5], a[6]) for a in tile_atoms if a[1] == 2]
    for copy in range(round(block_length / lx)):
        rows += [(1, a[2], a[3], a[4] + block_start + copy * lx, a[5], a[6]) for a in tile_atoms if a[1] == 1]
    with open(path + ".tmp", "w") as f:
        f.write("LAMMPS data file: a block of settled spheres at rest on a tiled base (validation/nonLocal/deposit)\n\n")
        f.write(f"{len(rows)} atoms\n2 atom types\n\n")
        f.write(f"0 {box_length:.17g} xlo xhi\n0 {tile_box['y']:.17g} ylo yhi\n0 {tile_box['z']:.17g} zlo zhi\n")
        f.write("0 0 0 xy xz yz\n\nAtoms # sphere\n\n")
        for i, (kind, diameter, density, x, y, z) in enumerate(rows, 1):
            f.write(f"{i} {kind} {diameter:.17g} {density:.17g} {x:.17g} {y:.17g} {z:.17g}\n")
    os.replace(path + ".tmp", path)
    return sum(1 for r in rows if r[0] == 1), sum(1 for r in rows if r[0] == 2)


def deposit_profile(box, atoms, bin_width=2.0):
    """The deposit's mass height h(x), its interior solid fraction and its thickness measures."""
    ly = box["y"]
    base = [a for a in atoms if a[1] == 2]
    mobile = [a for a in atoms if a[1] == 1]
    base_top = max(a[6] for a in base) + 0.5
    bin_of, order, volume = x_bins(box, mobile, bin_width)
    x = [(i + 0.5) * bin_width for i in range(len(order))]

    def surface_of(k):
        zs = sorted(a[6] for a in mobile if bin_of(a) == k)
        return zs[-max(1, len(zs) // 50)] + 0.5 if zs else base_top   # the top 2 % of centres, + radius
    top = max(volume)
    interior_volume, interior_space = 0.0, 0.0
    for j, k in enumerate(order):
        if volume[j] > 0.6 * top:
            z_surface = surface_of(k)
            lo, hi = base_top + 1.0, z_surface - 1.0
            if hi > lo:
                inside = sum(1 for a in mobile if bin_of(a) == k and lo <= a[6] < hi)
                interior_volume += inside * SPHERE
                interior_space += (hi - lo) * bin_width * ly
    phi = interior_volume / interior_space
    h = [v / (bin_width * ly * phi) for v in volume]
    m = depositThickness.thickness_measures(h, bin_width, 1.0)
    first, last = m.pop("first"), m.pop("last")
    return {"bin_width": bin_width, "x": [x[j] - x[first] for j in range(first, last + 1)],
            "h": [h[j] for j in range(first, last + 1)], "phi_interior": phi,
            "mobile": len(mobile), "base_top": base_top, **m}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--angles", default="23", help="comma-separated release angles in degrees")
    parser.add_argument("--block-height", type=float, default=16.0, help="nominal height H of the block in d")
    parser.add_argument("--block-length", type=float, default=40.0, help="block length L0 in d (a multiple of 10)")
    parser.add_argument("--box-length", type=float, default=200.0, help="periodic box length in d (a multiple of 10)")
    parser.add_argument("--width", type=float, default=10.0, help="box width in d")
    parser.add_argument("--max-time", type=float, default=1000.0, help="longest run in sqrt(d/g)")
    parser.add_argument("--rest-energy", default="1e-5", help="at rest: kinetic energy per mobile sphere below this (m g d)")
    parser.add_argument("--rest-time", default="10", help="... for this long (sqrt(d/g))")
    parser.add_argument("--work", default=os.path.join(here, "dem"), help="output folder (kept; resumes)")
    parser.add_argument("--bin", default=os.path.join(root, "platforms", "bin"), help="folder of granularChute")
    args = parser.parse_args()
    for name in ("block_height", "block_length", "box_length", "width", "max_time"):
        if getattr(args, name) <= 0:
            raise SystemExit(f"--{name.replace('_', '-')} must be > 0")
    if args.box_length < 3 * args.block_length:
        raise SystemExit("--box-length must be at least 3 times --block-length (the mass spreads)")
    os.makedirs(args.work, exist_ok=True)
    chute = os.path.join(args.bin, "granularChute")
    tile = os.path.join(args.work, f"tile-H{args.block_height:g}")
    angles = [float(a) for a in args.angles.split(",")]
    names = [os.path.join(args.work, f"a{angle:g}-H{args.block_height:g}-L{args.block_length:g}") for angle in angles]
    missing = [name for name in names if not os.path.exists(name + ".json")]
    # the tile's data file is not kept in git: settled again (the engine is deterministic) when a run needs it
    if missing and not (os.path.exists(tile + ".json") and os.path.exists(tile + ".data")):
        print(f"settling the tile (H = {args.block_height:g} d, 10 x {args.width:g} d, theta = 0) ...", flush=True)
        cpu = run([chute, "--quiet", "--threads", "1", "--angle", 0, "--height", args.block_height, "--length", 10,
                   "--width", args.width, "--time", 40, "--steady-window", 10, "--csv", "", "--profiles", "",
                   "--json", tile + ".json.part", "--write-final-data", tile + ".data"], log=tile + ".log")
        summary = json.load(open(tile + ".json.part"))
        summary["cpu_s"] = cpu
        write_json(tile + ".json", summary)
        os.remove(tile + ".json.part")
    tile_box, tile_atoms = read_data(tile + ".data") if missing else (None, None)
    for n, (angle, name) in enumerate(zip(angles, names)):
        if not os.path.exists(name + ".json"):
            mobile, base = write_block(name + "-start.data", tile_box, tile_atoms, args.box_length, 10.0,
                                       args.block_length)
            # cost: ~3.5e-4 CPU s per sphere and sqrt(d/g) (the 23 degree deposit: 2408 s for 650
            # sqrt(d/g) of 7332 mobile and 6312 base spheres, counted half), on a shared machine
            estimate = 3.5e-4 * (mobile + 0.5 * base) * args.max_time
            print(f"[{n + 1}/{len(angles)}] theta = {angle:g}: {mobile} mobile spheres on {base} base spheres, "
                  f"up to {args.max_time:g} sqrt(d/g); at most ~{estimate / 60:.0f} min of CPU "
                  f"(started {time.strftime('%H:%M')}; progress in {name}.log)", flush=True)
            cpu = run([chute, "--threads", "1", "--angle", angle, "--read-data", name + "-start.data",
                       "--time", args.max_time, "--stop-at-rest", args.rest_energy, "--rest-time", args.rest_time,
                       "--steady-window", float(args.rest_time), "--sample-every", 500,
                       "--csv", name + "-energy.csv", "--profiles", "", "--json", name + ".json.part",
                       "--write-final-data", name + "-final.data"], log=name + ".log")
            decimate(name + "-energy.csv")
            summary = json.load(open(name + ".json.part"))
            box, atoms = read_data(name + "-final.data")
            summary["deposit"] = deposit_profile(box, atoms)
            summary["motion"] = motion_of(box, atoms, read_velocities(name + "-final.data"), summary["deposit"])
            summary["cpu_s"] = cpu
            summary["protocol"] = {"block_height": args.block_height, "block_length": args.block_length,
                                   "box_length": args.box_length, "width": args.width, "max_time": args.max_time,
                                   "rest_energy": float(args.rest_energy), "rest_time": float(args.rest_time)}
            write_json(name + ".json", summary)
            os.remove(name + ".json.part")
        summary = json.load(open(name + ".json"))
        if "motion" not in summary and os.path.exists(name + "-final.data"):
            box, atoms = read_data(name + "-final.data")
            summary["motion"] = motion_of(box, atoms, read_velocities(name + "-final.data"), summary["deposit"])
            write_json(name + ".json", summary)
        d = summary["deposit"]
        print(f"theta = {angle:g}: at rest {summary['results']['at_rest']} (from {summary['results'].get('at_rest_from')}),"
              f" deposit {d['extent']:.0f} d long, thickness {d['thickness_middle_third']:.2f} d (middle third), "
              f"{d['thickness_running_10d']:.2f} d (largest 10 d mean), phi {d['phi_interior']:.3f}, "
              f"CPU {summary['cpu_s']:.0f} s", flush=True)


if __name__ == "__main__":
    main()
