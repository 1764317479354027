#!/usr/bin/python3
"""The DEM's expected pressure next to phiC against the model (issue 13,
results.md section 8g). Reads what granularFit --validate --average-packings
wrote: each averaged state names the table lines of its packings, so the
single packings are read back from exactly those lines; the model value of a
state is granularFit's (pModel), and the curves are granularFit's on a table
of states at a fine phi grid (its pHat column a placeholder). Nothing of the
law is evaluated here.

usage: ensemble.py OUT.md OUT.png DICTIONARY MU=AVERAGED.json=CURVE.json ...
  DICTIONARY: the name of the fit whose dictionaries made the model values (design, designPackings)
"""
import json
import math
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TOLERANCE = 0.15
MIN_PACKINGS = 3  # states with fewer packings are not this study's


def packings(source, cache):
    """pHat of each packing named by 'file:line+line+file:line'."""
    values, current = [], None
    for part in source.split("+"):
        if ":" in part:
            current, line = part.rsplit(":", 1)
        else:
            line = part
        if current not in cache:
            lines = open(current).read().splitlines()
            header = lines[0].split(",")
            cache[current] = (header.index("pHat"), lines)
        column, lines = cache[current]
        values.append(float(lines[int(line) - 1].split(",")[column]))
    return values


def main():
    out_md, out_png, dictionary = sys.argv[1:4]
    sets = [arg.split("=") for arg in sys.argv[4:]]
    cache = {}
    lines = ["# The DEM's expected pressure next to phiC (issue 13, section 8g)\n",
             "Written by `ensemble.py` from granularFit's `validation.json` (`--average-packings`). Per state: the "
             "packings' mean pHat with its standard error, their spread (sample s.d. / mean) and range (min, max / "
             "mean), the model's error against the mean, and how many single packings the model is within 15 % of. "
             "Model: the `" + dictionary + "` dictionary of the friction (`results/allMu-" + dictionary
             + "-mu*-weighted0.05`).\n"]
    summary = []
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.4))
    used = 0
    for mu, averaged, curve in sets:
        v = json.load(open(averaged))
        states = [s for s in v["tested"]["states"] if len(s["source"].split("+")) >= MIN_PACKINGS]
        states.sort(key=lambda s: (s["gammaHat"], s["phi"]))
        if not states:  # an ensemble still being swept
            continue
        phic = v["tested"]["constants"]["phiC"]
        lines += ["## mu = %s (phiC %.4f)\n" % (mu, phic),
                  "| phi | phi - phiC | gammaHat | packings | mean pHat (s.e.) | spread | min, max / mean | model / mean - 1 "
                  "| single packings within 15 % |",
                  "|---|---|---|---|---|---|---|---|---|"]
        within_mean = within_single = total_single = 0
        spreads = []
        for s in states:
            p = packings(s["source"], cache)
            mean = statistics.mean(p)
            spread = statistics.stdev(p) / mean
            spreads.append(spread)
            single = sum(1 for x in p if abs(s["pModel"] / x - 1) <= TOLERANCE)
            within_mean += abs(s["pError"]) <= TOLERANCE
            within_single += single
            total_single += len(p)
            lines.append("| %.3f | %+.4f | %g | %d | %.4g (%.1f %%) | %.0f %% | %.2f, %.2f | %+.1f %% | %d of %d |" % (
                s["phi"], s["phi"] - phic, s["gammaHat"], len(p), s["pHat"], 100 * s["pHatErr"] / s["pHat"],
                100 * spread, min(p) / mean, max(p) / mean, 100 * s["pError"], single, len(p)))
        summary.append("| %s | %d | %d of %d | %d of %d | %.0f %% / %.0f %% |" % (
            mu, len(states), within_mean, len(states), within_single, total_single,
            100 * statistics.median(spreads), 100 * max(spreads)))
        lines.append("")

        ax = axes.flat[used]
        used += 1
        rates = sorted({s["gammaHat"] for s in states})
        c = json.load(open(curve))["tested"]["states"]
        for rate, colour in zip(rates, ["C0", "C1", "C2", "C3"]):
            xs = sorted((s["phi"], s["pModel"]) for s in c if math.isclose(s["gammaHat"], rate))
            ax.semilogy([x for x, _ in xs], [y for _, y in xs], "-", color=colour, lw=1,
                        label="model, gammaHat %g" % rate)
            for s in (s for s in states if math.isclose(s["gammaHat"], rate)):
                p = packings(s["source"], cache)
                ax.scatter([s["phi"]] * len(p), p, s=6, color=colour, alpha=0.45)
                ax.errorbar([s["phi"]], [s["pHat"]], yerr=[2 * s["pHatErr"]], fmt="o", ms=5, color=colour,
                            mec="k", mew=0.6, capsize=2)
        ax.axvline(phic, color="0.5", lw=0.8, ls=":")
        ax.set_title("mu = %s: packings (dots), their mean ± 2 s.e., %s model (line)" % (mu, dictionary), fontsize=9)
        ax.set_xlabel("phi")
        ax.set_ylabel("pHat")
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[used:]:
        ax.axis("off")
    lines[2:2] = ["| mu | states | model within 15 % of the mean | model within 15 % of single packings | spread: median / "
                  "largest |", "|---|---|---|---|---|"] + summary + [""]
    open(out_md, "w").write("\n".join(lines) + "\n")
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)


if __name__ == "__main__":
    main()
