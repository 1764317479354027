"""results.md and the PNGs of the DEM-to-continuum chute chain (imported by chain.py).
Model curves come from layerFlowProfile and OpenFOAM (chain.py), never from here."""

import math
import os
import statistics
import sys

LABELS = {("fit", "p"): "our fit, eta vs p", ("paper", "p"): "paper's (mu = 0.5), eta vs p",
          ("fit", "szz"): "our fit, eta vs sigma_zz", ("paper", "szz"): "paper's, eta vs sigma_zz"}


def metrics(c, entry, units):
    """Surface velocity and bulk profile errors of one continuum solution against the DEM."""
    V = units["VELOCITY_UNIT"]
    D = units["D"]
    dem = c["summary"]["results"]
    us = dem["surface_velocity"]
    if "error" in entry:
        return None
    ys = [(row["z"] - c["z0"]) * D for row in c["bulk"]]
    uc = [interpolate(entry["z"], entry["u"], y) / V for y in ys]
    diff = [a - row["u"] for a, row in zip(uc, c["bulk"])]
    m = dict(surface=entry["surface"] / V, surfaceError=entry["surface"] / V / us - 1,
             L2=math.sqrt(sum(x * x for x in diff) / len(diff)) / us, Linf=max(abs(x) for x in diff) / us,
             cpu=entry.get("cpu", float("nan")))
    if "I" in entry:
        Ic = [interpolate(entry["z"], entry["I"], y) for y in ys]
        m["Ierror"] = statistics.median(a / row["I"] - 1 for a, row in zip(Ic, c["bulk"]))
    if "change" in entry:
        m["change"] = entry["change"]
    return m


def interpolate(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    lo, hi = 0, len(xs) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    w = (x - xs[lo]) / (xs[hi] - xs[lo])
    return (1 - w) * ys[lo] + w * ys[hi]


def pct(x):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{100 * x:+.1f} %"


def write(report_dir, out, dem, results, cfg, useOpenFOAM, units):
    V, D = units["VELOCITY_UNIT"], units["D"]
    lines = []
    w = lines.append
    w("# DEM to continuum: the chute (issue 12, part 2)\n")
    import time
    cpu = "unknown CPU"
    try:
        cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    w(f"Report written {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} on {cpu}, {os.cpu_count()} vCPUs "
      f"(shared with other jobs; every run one thread, nice 5). CPU times: DEM from the runs' own records, "
      f"continuum per solver call (OpenFOAM: blockMesh + setFields + interFoam + postProcess).\n")
    w(f"Written by `validation/demToContinuum/chute/run` ({results['mode']} mode). "
      f"Continuum in SI with d = {D:g} m, rhoS = {units['RHO_S']:g} kg/m3, g = {units['G']:g} m/s2, "
      f"k = K m g/d = {units['K_SI']:.4g} N/m (K = {units['K']:g}), rho = rhoS x the DEM's bulk phi, "
      f"layer height = the DEM's mass height (mobile volume / (area bulk phi)); "
      f"the continuum base is put at the DEM's surface minus that height. Profiles in chute units "
      f"(u in sqrt(g d) = {V:.4g} m/s, z in d). Bulk bins: 2 d above the highest base centre to 2 d "
      f"below the surface. L2, Linf: r.m.s. and largest |u_continuum - u_DEM| over those bins, "
      f"relative to the DEM's surface velocity.\n")

    w("## Fitted constants\n")
    w(f"Simple-shear sweep (granularSweep, mu = 0.5, e = 0.88313, Hooke, k_t = 2/7 k_n: the chute's contact "
      f"law): phi = {cfg['phis']} x gammaHat = {cfg['rates']} and (phi, gammaHat) = {cfg['extraStates']}, N = {cfg['particles']}, strain {cfg['strain']} "
      f"(transient {cfg['transient']}); {results['sweepStates']} states, {results['sweepWall']:.0f} s of engine "
      f"wall time (one at a time). granularFit options: `{' '.join(cfg['fit'])}`.\n")
    w("| constant | fitted |")
    w("|---|---|")
    for k, v in results["fitted"].items():
        w(f"| {k} | {v:.5g} |")
    w("")

    w("## DEM chutes\n")
    w("| h | theta | tan theta | steady | averaged over t | surface u | bulk phi | bulk tau/sigma_zz | "
      "median bulk I | CPU s | source |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    for (h, a), c in dem.items():
        r = c["summary"]["results"]
        tau = statistics.mean(row["tau"] / row["sigma_zz"] for row in c["bulk"])
        w(f"| {h} | {a} | {math.tan(math.radians(a)):.4f} | {'yes' if r['steady'] else 'no'} | "
          f"{r['steady_from']:.0f}–{c['t']} | {r['surface_velocity']:.3g} | {r['bulk_phi']:.3f} | {tau:.4f} | "
          f"{statistics.median(row['I'] for row in c['bulk']):.3f} | {c['cpu']:.0f} | `{c['source']}` |")
    w("")

    w("## Continuum against DEM\n")
    w("Surface velocity (sqrt(g d)) and its error, bulk L2 / Linf of u, median relative error of I in the "
      "bulk bins; 'eta vs sigma_zz': the continuum's p is the gradient-direction normal stress sigma_zz and "
      "the law is evaluated at p_mean = sigma_zz / r (tau/p_mean = r tan theta; layerFlowProfile "
      "--normal-stress-ratio r, the OpenFOAM model's entry normalStressRatio r), r = "
      "sigma_zz/p measured in simple shear at the chute's bulk state (table below). OpenFOAM: "
      "tutorials/chute (interFoam, 32 cells across the layer), last write against the one before.\n")
    w("| h | theta | constants | solver | u_s | u_s error | L2 | Linf | I error | CPU s |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    table = []
    for (h, a), c in dem.items():
        for (name, mapping, solver), entry in sorted(c["continuum"].items(), key=lambda kv: (kv[0][1], kv[0][0],
                                                                                          kv[0][2])):
            m = metrics(c, entry, units)
            label = LABELS[(name, mapping)]
            if m is None:
                w(f"| {h} | {a} | {label} | {solver} | — | {entry['error'][:80]} | | | | |")
                continue
            extra = f" (change {100 * m['change']:.2g} %)" if "change" in m else ""
            w(f"| {h} | {a} | {label} | {solver}{extra} | {m['surface']:.3g} | {pct(m['surfaceError'])} | "
              f"{100 * m['L2']:.1f} % | {100 * m['Linf']:.1f} % | {pct(m.get('Ierror'))} | {m['cpu']:.2f} |")
            table.append(((h, a, name, mapping, solver), m))
    results["table"] = table
    w("")

    w("## phi against the inverse pressure law at the DEM's local p and gammaDot\n")
    w("| h | theta | DEM bulk phi (median) | law phi, our fit: mean / max |phi_law - phi_DEM| | "
      "law phi, paper's: mean / max |")
    w("|---|---|---|---|---|")
    for (h, a), c in dem.items():
        phis = [row["phi"] for row in c["bulk"]]
        cells = []
        for name in ("fit", "paper"):
            dphi = [x - y for x, y in zip(c["phiLaw"][name], phis)]
            cells.append(f"{statistics.mean(dphi):+.4f} / {max(abs(x) for x in dphi):.4f}")
        w(f"| {h} | {a} | {statistics.median(phis):.4f} | {cells[0]} | {cells[1]} |")
    w("")

    w("## Normal stresses: sigma_zz/p (z = gradient direction in both) \n")
    w("| h | theta | chute bulk sigma_zz/p | chute sigma_yy/p | shear state (phi, gammaHat) | shear sigma_zz/p | "
      "shear sigma_yy/p | shear sigma_xx/p | shear eta | chute bulk eta = tau/p |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for (h, a), c in dem.items():
        s = c["shear"]
        eta = statistics.mean(row["eta"] for row in c["bulk"])
        w(f"| {h} | {a} | {c['ratioChute']:.3f} | {c['ratioYYChute']:.3f} | ({c['phiBulk']:.3f}, "
          f"{c['gammaHatBulk']:.2e}) | {s['ratioZZ']:.3f} | {s['ratioYY']:.3f} | {s['ratioXX']:.3f} | "
          f"{s['eta']:.4f} | {eta:.4f} |")
    w("")

    w("## Range of steady angles\n")
    w("Continuum: tan theta between eta(I -> 0) = etaS and eta(I -> inf) = etaS + alpha1 (with eta against "
      "sigma_zz: tan theta = eta / r, r the mean shear sigma_zz/p above).\n")
    rMean = statistics.mean(c["shear"]["ratioZZ"] for c in dem.values())
    w("| constants | etaS | etaS + alpha1 | theta range (eta vs p) | theta range (eta vs sigma_zz, r = "
      f"{rMean:.3f}) |")
    w("|---|---|---|---|---|")
    for name, (lo, hi) in results["limits"].items():
        w(f"| {name} | {lo:.4f} | {hi:.4f} | {math.degrees(math.atan(lo)):.2f}–{math.degrees(math.atan(hi)):.2f} | "
          f"{math.degrees(math.atan(lo / rMean)):.2f}–{math.degrees(math.atan(hi / rMean)):.2f} |")
    w("")
    open(os.path.join(report_dir, "results.md.tmp"), "w").write("\n".join(lines) + "\n")
    os.replace(os.path.join(report_dir, "results.md.tmp"), os.path.join(report_dir, "results.md"))
    plots(report_dir, dem, units)


def plots(report_dir, dem, units):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("report: matplotlib missing, no plots", file=sys.stderr)
        return
    V, D = units["VELOCITY_UNIT"], units["D"]
    styles = {("fit", "p", "layerFlow"): ("C0", "-"), ("paper", "p", "layerFlow"): ("C1", "--"),
              ("fit", "szz", "layerFlow"): ("C2", ":"), ("paper", "szz", "layerFlow"): ("C3", "-.")}
    for quantity in ("u", "phi", "I"):
        fig, axes = plt.subplots(1, len(dem), figsize=(3.2 * len(dem), 4), squeeze=False)
        for ax, ((h, a), c) in zip(axes[0], dem.items()):
            rows = [row for row in c["profiles"] if row["phi"] > 0.05]
            z = [row["z"] - c["z0"] for row in rows]
            ax.errorbar([row[quantity] for row in rows], z, xerr=[row[quantity + "_stderr"] for row in rows],
                        fmt="ko", ms=3, label="DEM (granularChute)")
            for key, (color, ls) in styles.items():
                e = c["continuum"].get(key)
                if not e or "error" in e:
                    continue
                if quantity == "u":
                    ax.plot([x / V for x in e["u"]], [x / D for x in e["z"]], color=color, ls=ls,
                            label=LABELS[key[:2]])
                elif quantity == "I":
                    ax.plot(e["I"][:-1], [x / D for x in e["z"][:-1]], color=color, ls=ls, label=LABELS[key[:2]])
                elif key[1] == "p":
                    ax.plot(e["phi"], [x / D for x in e["zPhi"]], color=color, ls=ls,
                            label=LABELS[key[:2]] + " (own p, gammaDot)")
            if quantity == "u":
                for key, marker, color in ((("fit", "p"), "s", "C0"), (("paper", "p"), "^", "C1"),
                                           (("fit", "szz"), "D", "C2")):
                    e = c["continuum"].get(key + ("OpenFOAM",))
                    if e and "error" not in e:
                        ax.plot([x / V for x in e["u"]], [x / D for x in e["z"]], marker, mfc="none", ms=4,
                                color=color, label=f"OpenFOAM, {LABELS[key]}")
            if quantity == "phi":
                ys = [row["z"] - c["z0"] for row in c["bulk"]]
                for name, marker in (("fit", "x"), ("paper", "+")):
                    ax.plot(c["phiLaw"][name], ys, marker, color="C0" if name == "fit" else "C1",
                            label=f"law at DEM p, gammaDot ({name})")
                ax.set_xlim(0.5, 0.62)
            if quantity == "I":
                ax.set_xlim(0, 0.5)
            ax.set_title(f"h = {h}, theta = {a}")
            ax.set_xlabel({"u": "u [sqrt(g d)]", "phi": "phi", "I": "I"}[quantity])
            ax.set_ylabel("height above the continuum base [d]")
        # One legend for every panel's curves (some runs, e.g. OpenFOAM vs sigma_zz, are in one panel only).
        labelled = {}
        for ax in axes[0]:
            for handle, label in zip(*ax.get_legend_handles_labels()):
                labelled.setdefault(label, handle)
        axes[0][0].legend(list(labelled.values()), list(labelled.keys()), fontsize=6)
        fig.tight_layout()
        fig.savefig(os.path.join(report_dir, f"{quantity}.png"), dpi=110)
        plt.close(fig)


def check(dem, tolerance):
    """Quick-mode check: finite, positive, monotone profiles and the fitted-constant surface velocity
    within the tolerance of the DEM's."""
    ok = True
    for (h, a), c in dem.items():
        e = c["continuum"].get(("fit", "p", "layerFlow"))
        if not e or "error" in e:
            print(f"check: h = {h}, theta = {a}: no continuum profile with the fitted constants "
                  f"({e.get('error') if e else 'missing'})")
            return 1
        u = e["u"]
        if not all(math.isfinite(x) for x in u) or u[-1] <= 0 or any(b < a_ - 1e-12 for a_, b in zip(u, u[1:])):
            print(f"check: h = {h}, theta = {a}: fitted-constant profile not finite, positive and increasing")
            ok = False
        us = c["summary"]["results"]["surface_velocity"]
        err = e["surface"] / math.sqrt(9.81e-3) / us - 1
        verdict = abs(err) <= tolerance
        print(f"check: h = {h}, theta = {a}: surface velocity fit {e['surface'] / math.sqrt(9.81e-3):.3f}, DEM "
              f"{us:.3f} sqrt(g d) ({100 * err:+.1f} %, tolerance {100 * tolerance:g} %): "
              f"{'PASS' if verdict else 'FAIL'}")
        ok = ok and verdict
    return 0 if ok else 1
