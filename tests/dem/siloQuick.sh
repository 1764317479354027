#!/bin/bash
# dem.silo.quick: a reduced DEM silo (width 20, depth 4, fill 20, D = 8 d,
# default contact law) through granularSilo; fails unless the discharge is
# steady with W > 0, the mobile count is conserved in every row of the time
# series, and the summary has the fields the continuum comparison and the
# LAMMPS deck read.
#   siloQuick.sh <granularSilo> <work folder>
set -euo pipefail
silo=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
"$silo" --width 20 --depth 4 --fill 20 --orifice 8 --settle-time 20 --time 40 --transient 10 --quiet \
    --json "$work/silo.json" --csv "$work/silo.csv" --profiles "$work/profiles.csv" --write-data "$work/silo.data"
/usr/bin/python3 - "$work" <<'PY'
import csv, json, sys
work = sys.argv[1]
j = json.load(open(work + "/silo.json"))
for section, keys in {
    "input": ["width", "depth", "fill", "orifice", "fall", "settle_time", "time", "reinsert_every", "transient",
              "mu", "restitution", "stiffness", "kt_ratio", "gammat_ratio", "dt_fraction", "blocks"],
    "results": ["steady", "averaged_from", "averaged_to", "intervals", "removed", "removed_total", "W",
                "W_first_half", "W_second_half", "phi_bulk", "rho_bulk", "beverloo", "W_orifice_profile",
                "mobile_conserved"],
    "lammps": ["box", "k_n", "gamma_n", "k_t", "gamma_t", "mu", "dt", "g", "drain_z", "insert_z", "insert_x",
               "inner_x", "insert_min_distance", "insert_tries", "reinsert_every", "frozen_atoms", "mobile_atoms"],
    "metadata": ["version", "mobile_particles", "wall_particles", "floor_particles", "plug_particles", "steps",
                 "run_steps", "cpu_time_s", "wall_time_s", "particle_steps_per_s", "complete", "settled",
                 "wall_roughness", "floor_roughness"],
}.items():
    missing = [k for k in keys if k not in j[section]]
    assert not missing, "%s lacks %s" % (section, missing)
r = j["results"]
W = r["W"]["mean"]
assert W > 0 and r["removed"] > 100, "no discharge: W = %g, removed %d" % (W, r["removed"])
assert r["steady"], "not steady: halves %g and %g" % (r["W_first_half"]["mean"], r["W_second_half"]["mean"])
assert r["mobile_conserved"] and j["metadata"]["complete"]
Wp = r["W_orifice_profile"]["mean"]
assert abs(Wp - W) < 0.2 * W, "the orifice profiles' flux %g is not W = %g" % (Wp, W)
rows = list(csv.DictReader(open(work + "/silo.csv")))
counts = {int(row["mobile"]) for row in rows}
assert counts == {j["metadata"]["mobile_particles"]}, "mobile count not conserved: %s" % counts
assert int(rows[-1]["removed"]) == r["removed_total"]
atoms = int(open(work + "/silo.data").read().split(" atoms")[0].split()[-1])
assert atoms == j["lammps"]["frozen_atoms"] + j["lammps"]["mobile_atoms"]
print("PASS: W = %.4g +- %.2g m g^1/2 d^-3/2 (%d removed over t = %.1f-%.1f; orifice profiles %.4g), phi_bulk %.3f, "
      "W/(rho_b g^1/2 D^1.5) = %.3f" % (W, r["W"]["stderr"], r["removed"], r["averaged_from"], r["averaged_to"], Wp,
                                        r["phi_bulk"], r["beverloo"]["mean"]))
PY
