#!/usr/bin/python3
"""DEM against DEM (issue 13, results.md section 6): pHat of a training table at the held-out
protocol (N = 2000, strain 10, transient 3; one mu, 0.5 or 0.3) over pHat of results-full
(N = 1000, strain 4, transient 1) at the same (mu, phi, gammaHat), both seed 1. No model value is
evaluated here.

usage: protocol.py OUT.md NEW.csv OLD.csv
"""
import csv
import sys


def table(path, mu):
    rows = {}
    for r in csv.DictReader(open(path)):
        if float(r["mu"]) == mu:
            rows[(float(r["phi"]), float(r["gammaHat"]))] = r
    return rows


def main():
    mu = float(next(csv.DictReader(open(sys.argv[2])))["mu"])  # the training table's friction
    out, new, old = sys.argv[1], table(sys.argv[2], mu), table(sys.argv[3], mu)
    rates = sorted(set(g for _, g in new))
    lines = ["# Protocol effect on the DEM states, mu = %g\n" % mu,
             "pHat(N = 2000, strain 10) / pHat(N = 1000, strain 4) - 1 at the same phi and gammaHat "
             "(`%s` over `%s`); '*': mean overlap of either state above 0.07 (not fitted); '–': not in both.\n"
             % (sys.argv[2], sys.argv[3]),
             "| phi | " + " | ".join("%g" % g for g in rates) + " |", "|---|" + "---|" * len(rates)]
    for phi in sorted(set(p for p, _ in new) & set(p for p, _ in old)):
        cells = []
        for g in rates:
            a, b = new.get((phi, g)), old.get((phi, g))
            if a is None or b is None:
                cells.append("–")
                continue
            flag = "*" if max(float(a["overlap"]), float(b["overlap"])) > 0.07 else ""
            cells.append("%+.1f %%%s" % (100 * (float(a["pHat"]) / float(b["pHat"]) - 1), flag))
        lines.append("| %.3f | %s |" % (phi, " | ".join(cells)))
    open(out, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
