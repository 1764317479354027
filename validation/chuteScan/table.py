#!/usr/bin/python3
"""Table of granularChute runs (one JSON + profiles CSV per run, named
h<h>a<angle>[t<time>].json / ...-p.csv in DIR, as `run` writes them):
theta, h, steady (the code's criterion) and from when, kinetic energy,
surface velocity, bulk phi, flux, tau/sigma_zz in the bulk against
tan theta, CPU time (user, /usr/bin/time) and loop wall time, and a Bagnold fit of u(z) in the flowing layer.

Bagnold: u(z) = u_s - A (H - y)^1.5 with y = z - z0 the height above the
base and H = surface - z0 (Silbert et al. 2001, eq. 9 form
u ~ h^1.5 - (h - y)^1.5 plus a slip u_s - A H^1.5), fitted by least squares
in (u_s, A) for the bins from z0 + 1 to surface - 1, z0 = base_top; the
column gives the r.m.s. residual over the surface velocity, and the same
for a straight line (a linear profile) to tell the shapes apart.

Usage: table.py DIR > table.md
"""
import csv
import glob
import json
import math
import os
import re
import sys


def fit(xs, ys):
    """Least squares y = a + b x; r.m.s. residual."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    a = my - b * mx
    return a, b, math.sqrt(sum((y - a - b * x) ** 2 for x, y in zip(xs, ys)) / n)


def main():
    d = sys.argv[1]
    rows = []
    for js in glob.glob(os.path.join(d, "h*a*.json")):
        m = re.match(r"h([\d.]+)a([\d.]+)(t[\d.]+)?\.json", os.path.basename(js))
        if not m:
            continue
        j = json.load(open(js))
        r, meta = j["results"], j["metadata"]
        prof = list(csv.DictReader(open(js[:-5] + "-p.csv")))
        z0, zs = meta["base_top"], r["surface_z"]
        sel = [p for p in prof if z0 + 1.0 <= float(p["z"]) <= zs - 1.0]
        bag = lin = float("nan")
        eta = float("nan")
        if len(sel) >= 3 and r["surface_velocity"] > 0.05:
            H = zs - z0
            ys = [float(p["u"]) for p in sel]
            xs = [max(H - (float(p["z"]) - z0), 0.0) ** 1.5 for p in sel]
            bag = fit(xs, ys)[2] / r["surface_velocity"]
            lin = fit([float(p["z"]) for p in sel], ys)[2] / r["surface_velocity"]
        bulk = [p for p in prof if z0 + 2.0 <= float(p["z"]) <= zs - 2.0]
        if bulk:
            eta = sum(float(p["tau"]) / float(p["sigma_zz"]) for p in bulk) / len(bulk)
        cpu = float("nan")
        if os.path.exists(js[:-5] + ".time"):   # /usr/bin/time -f "%U %e": user CPU and wall of the process
            cpu = float(open(js[:-5] + ".time").read().split()[0])
        rows.append((float(m.group(2)), float(m.group(1)), r, meta, bag, lin, eta, j["input"], cpu))
    rows.sort(key=lambda x: (x[1], x[0]))
    print("| theta | h | steady (from t) | KE (m g d) | surface u (sqrt(g d)) | bulk phi | flux | "
          "tau/sigma_zz bulk (tan theta) | Bagnold rms/u_s | linear rms/u_s | state, run length | CPU s | wall s (loop) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for a, h, r, meta, bag, lin, eta, inp, cpu in rows:
        st = f"yes ({r['steady_from']:.0f})" if r["steady"] else "no"
        ke = r["kinetic_energy"]
        state = "rest" if ke["mean"] < 1e-3 else ("flow" if r["steady"] else "accel./unsteady")
        print(f"| {a:g} | {h:g} | {st} | {ke['mean']:.3g} ± {ke['stderr']:.1g} | {r['surface_velocity']:.3g} | "
              f"{r['bulk_phi']:.3f} | {r['flux']['mean']:.3g} | {eta:.3f} ({r['tan_theta']:.3f}) | "
              f"{bag:.3f} | {lin:.3f} | {state}, {inp['time']:g} | {cpu:.0f} | {meta['run_time_s']:.0f} |")


if __name__ == "__main__":
    main()
