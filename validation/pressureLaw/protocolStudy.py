#!/usr/bin/python3
"""DEM against DEM next to phiC (issue 13, results.md section 8): how pHat at
phi = phiC - 0.008 ... + 0.008 depends on the number of particles, the strain
and the initial packing (seed). The reference is the training table's state
(N = 2000, strain 10, transient 3, seed 1). No model value is evaluated here.

usage: protocolStudy.py OUT.md OUT.png TRAINING.csv HELDOUT_MU03.csv STUDY_DIR
"""
import csv
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

VARIANTS = [("N = 1000, strain 10", "N1000-strain10.csv"), ("N = 4000, strain 10", "N4000-strain10.csv"),
            ("N = 2000, strain 4 (transient 1)", "N2000-strain4.csv"), ("N = 2000, strain 20", "N2000-strain20.csv")]


def rows(path, mu=None):
    if not os.path.exists(path):
        return []
    return [r for r in csv.DictReader(open(path)) if mu is None or abs(float(r["mu"]) - mu) < 1e-9]


def key(r):
    return (round(float(r["phi"]), 4), float(r["gammaHat"]))


def main():
    out_md, out_png, training, held03, study = sys.argv[1:6]
    reference = {key(r): r for r in rows(training, 0.5) if int(r["seed"]) == 1 and int(r["N"]) == 2000}
    states = sorted({key(r) for name, f in VARIANTS for r in rows(os.path.join(study, f))})
    lines = ["# pHat next to phiC: particles, strain, initial packing (mu = 0.5 unless stated)\n",
             "Written by `protocolStudy.py` from the DEM tables alone. Reference: the training table's state "
             "(`%s`, N = 2000, strain 10, transient 3, seed 1); cells: pHat / pHat(reference) - 1, "
             "and the state's own block error pHatErr/pHat in brackets.\n" % training,
             "## Particles and strain (seed 1)\n",
             "| phi | gammaHat | pHat (reference) | " + " | ".join(n for n, _ in VARIANTS) + " |",
             "|---|---|---|" + "---|" * len(VARIANTS)]
    tables = {f: {key(r): r for r in rows(os.path.join(study, f))} for _, f in VARIANTS}
    for s in states:
        ref = reference.get(s)
        if ref is None:
            continue
        pref = float(ref["pHat"])
        cells = []
        for _, f in VARIANTS:
            r = tables[f].get(s)
            cells.append("–" if r is None else "%+.0f %% (%.0f %%)" % (
                100 * (float(r["pHat"]) / pref - 1), 100 * float(r["pHatErr"]) / float(r["pHat"])))
        lines.append("| %.3f | %g | %.4g (%.0f %%) | %s |" % (s[0], s[1], pref, 100 * float(ref["pHatErr"]) / pref,
                                                              " | ".join(cells)))
    # Seeds: mu = 0.5 (seed 1 from the training table, 2 and 3 from the study),
    # mu = 0.3 (seeds 1, 2, 3 from the study, 7 from the held-out set).
    seed_sets = {0.5: rows(training, 0.5) + rows(os.path.join(study, "seeds-mu0.5.csv")),
                 0.3: rows(os.path.join(study, "seeds-mu0.3.csv")) + rows(held03, 0.3)}
    lines += ["\n## Initial packings (N = 2000, strain 10, transient 3)\n",
              "pHat per seed and the seeds' spread (max/min - 1); the held-out set at mu = 0.3 is seed 7.\n",
              "| mu | phi | gammaHat | pHat per seed | spread |", "|---|---|---|---|---|"]
    spreads = []
    for mu, rs in seed_sets.items():
        study_states = {key(r) for r in rows(os.path.join(study, "seeds-mu%g.csv" % mu))}
        by_state = {}
        for r in rs:
            if key(r) in study_states and int(r["N"]) == 2000 and abs(float(r["strain"]) - 10) < 1e-9:
                by_state.setdefault(key(r), {})[int(r["seed"])] = float(r["pHat"])
        for s in sorted(by_state):
            seeds = by_state[s]
            if len(seeds) < 2:
                continue
            spread = max(seeds.values()) / min(seeds.values()) - 1
            spreads.append((mu, s, seeds, spread))
            lines.append("| %g | %.3f | %g | %s | %.0f %% |" % (mu, s[0], s[1], ", ".join(
                "%d: %.4g" % (k, v) for k, v in sorted(seeds.items())), 100 * spread))
    if spreads:
        lines.append("\nMedian spread %.0f %%, largest %.0f %% (%d states)." % (
            100 * statistics.median(x[3] for x in spreads), 100 * max(x[3] for x in spreads), len(spreads)))
    open(out_md, "w").write("\n".join(lines) + "\n")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for (name, f), marker in zip(VARIANTS, "os^v"):
        xs, ys = [], []
        for s, r in tables[f].items():
            if s in reference:
                xs.append(s[0] + (0.0004 if s[1] > 5e-3 else -0.0004))
                ys.append(float(r["pHat"]) / float(reference[s]["pHat"]))
        axes[0].scatter(xs, ys, marker=marker, label=name)
    axes[0].axhline(1.0, color="k", lw=0.8)
    axes[0].axhspan(0.85, 1.15, color="0.9", zorder=0)
    axes[0].set_xlabel("phi (left of each phi: gammaHat 1e-3, right: 1e-2)")
    axes[0].set_ylabel("pHat / pHat(N = 2000, strain 10, seed 1)")
    axes[0].set_yscale("log")
    axes[0].legend(fontsize=7)
    axes[0].set_title("mu = 0.5: particles and strain", fontsize=9)
    for mu, s, seeds, spread in spreads:
        x = s[0] + (0.0004 if s[1] > 5e-3 else -0.0004)
        mean = statistics.mean(seeds.values())
        axes[1].scatter([x] * len(seeds), [v / mean for v in seeds.values()],
                        color="C0" if mu == 0.5 else "C3", s=14)
    axes[1].axhspan(0.85, 1.15, color="0.9", zorder=0)
    axes[1].set_xlabel("phi (blue mu = 0.5, red mu = 0.3; left 1e-3, right 1e-2)")
    axes[1].set_ylabel("pHat / mean over seeds")
    axes[1].set_title("initial packings (seeds)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)


if __name__ == "__main__":
    main()
