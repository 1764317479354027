"""Compare the steady velocity profile u_x(z) of a one-dimensional layer case
(shear cell, chute) with the profile of the law from layerFlowProfile, print
a one-line verdict and plot both. Shared by the tutorials' checkProfile."""

import bisect
import csv
import io
import os
import subprocess
import sys

import foamCase

projectDir = os.environ.get("GRANULAR_PROJECT_DIR",
                            os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def law_profile(arguments):
    """(z, u, header lines) of layerFlowProfile run with the given arguments."""
    appBin = os.environ.get("FOAM_USER_APPBIN", os.path.join(projectDir, "platforms", "bin"))
    out = subprocess.run([os.path.join(appBin, "layerFlowProfile")] + [str(a) for a in arguments],
                         check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(line for line in io.StringIO(out) if not line.startswith("#")))
    return [float(r["z"]) for r in rows], [float(r["u"]) for r in rows]


def model_cap(case):
    """The nuMax [m2/s] and capForm of the case's ChialvoSunSundaresan model
    (the grains' phase in interFoam cases), macros expanded; None for another
    model."""
    path = os.path.join(case, "constant", "transportProperties")
    errors = []
    for prefix in ("grains/", ""):
        model = subprocess.run(["foamDictionary", "-entry", prefix + "transportModel", "-value", path],
                               capture_output=True, text=True)
        if model.returncode == 0:
            if model.stdout.strip() != "ChialvoSunSundaresan":
                return None
            cap = subprocess.run(["foamDictionary", "-entry", prefix + "ChialvoSunSundaresanCoeffs/nuMax",
                                  "-value", path], capture_output=True, text=True)
            if cap.returncode != 0:
                return None
            form = subprocess.run(["foamDictionary", "-entry", prefix + "ChialvoSunSundaresanCoeffs/capForm",
                                   "-value", path], capture_output=True, text=True)
            parameters = foamCase.read_parameters(os.path.join(case, "constant", "caseParameters"))
            expand = lambda text: parameters[text[1:]] if text.startswith("$") else text  # caseParameters macros
            value = expand(cap.stdout.split()[0].rstrip(";"))
            capForm = expand(form.stdout.split()[0].rstrip(";")) if form.returncode == 0 else "hard"
            return float(value), str(capForm)
        errors.append(model.stderr.strip())
    raise RuntimeError(f"no transportModel in {path} (foamDictionary: {errors[-1][:200]})")


def capped_comparison(case, law_arguments, points, u, scale, scale_name, uLaw, zLaw):
    """One line: the error of (points, u) against the law capped at the
    model's nuMax (what the discretisation should reproduce, whatever the
    cap does to the physics) and the cap's own change of the law's profile;
    None if the case's model has no cap. Separates numerical error from the
    cap's."""
    model = model_cap(case)
    if model is None:
        return None
    nu_max, cap_form = model
    zCap, uCap = law_profile(["--nu-max", nu_max, "--cap-form", cap_form] + law_arguments)
    numerics = max(abs(ui - interpolate(zCap, uCap, zi)) for zi, ui in zip(points, u)) / scale
    cap = max(abs(a - interpolate(zLaw, uLaw, zi)) for zi, a in zip(zCap, uCap)) / scale
    return (f"against the law capped at the model's nuMax = {nu_max:g} m2/s ({cap_form}): max |u - u_capped|/{scale_name} = "
            f"{100 * numerics:.3f} % (the cap itself moves the law's profile by {100 * cap:.3f} %)")


def interpolate(xs, ys, x):
    i = min(max(bisect.bisect_left(xs, x), 1), len(xs) - 1)
    w = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
    return (1 - w) * ys[i - 1] + w * ys[i]


def solver_convergence(case):
    """The solver's own word on convergence (SIMPLE residualControl), if any."""
    for name in sorted(os.listdir(case)):
        if name.startswith("log.") and "Foam" in name:
            with open(os.path.join(case, name)) as log:
                found = [line.strip() for line in log if "converged in" in line]
            if found:
                return found[-1]
    return None


def steadiness(case, t, u, alpha_field):
    """For transient runs: the largest change of u since the previous write."""
    times = foamCase.time_directories(case)
    if len(times) < 3:  # the initial time does not count
        return f"t = {t:g} s"
    tPrev, previous = times[-2]
    n = len(foamCase.read_internal_field(os.path.join(times[-1][1], "Cz")))
    uPrev = [v[0] for v in foamCase.read_internal_field(os.path.join(previous, "U"), n)]
    if alpha_field:
        alpha = foamCase.read_internal_field(os.path.join(times[-1][1], alpha_field), n)
        uPrev = [x for x, a in zip(uPrev, alpha) if a >= 0.5]
    change = max(abs(a - b) for a, b in zip(u, uPrev)) / max(abs(x) for x in u)
    return f"t = {t:g} s, change since t = {tPrev:g} s: {100 * change:.2g} %"


def check(case, name, law_arguments, scale, scale_name, tolerance, plot, alpha_field=None):
    """Max |u - u_law| / scale over the cells (those with alpha >= 0.5 when
    alpha_field is given). Returns (passed, error, details) after printing."""
    t, latest = foamCase.latest_time(case)
    z = foamCase.read_internal_field(os.path.join(latest, "Cz"))
    u = [v[0] for v in foamCase.read_internal_field(os.path.join(latest, "U"))]
    if alpha_field:
        alpha = foamCase.read_internal_field(os.path.join(latest, alpha_field), len(z))
        keep = [i for i, a in enumerate(alpha) if a >= 0.5]
        z, u = [z[i] for i in keep], [u[i] for i in keep]
    zLaw, uLaw = law_profile(law_arguments)
    errors = [abs(ui - interpolate(zLaw, uLaw, zi)) / scale for zi, ui in zip(z, u)]
    worst = max(range(len(errors)), key=errors.__getitem__)

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(4.5, 4.5))
        ax.plot(uLaw, [x * 1e3 for x in zLaw], "k-", label="law (layerFlowProfile)")
        ax.plot(u, [x * 1e3 for x in z], "o", ms=3, label=f"OpenFOAM, {len(z)} cells")
        ax.set_xlabel("u [m/s]")
        ax.set_ylabel("z [mm]")
        ax.set_title(f"{name}: max error {100 * errors[worst]:.2f} % of {scale_name}")
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(case, plot), dpi=120)
    except ImportError:
        print("checkProfile: matplotlib missing, no plot", file=sys.stderr)

    state = solver_convergence(case) or steadiness(case, t, u, alpha_field)
    passed = errors[worst] <= tolerance
    print(f"{name}: max |u - u_law|/{scale_name} = {100 * errors[worst]:.3f} % at z = {1e3 * z[worst]:.2f} mm "
          f"over {len(z)} cells ({state}): {'PASS' if passed else 'FAIL'} (tolerance {100 * tolerance:g} %)")
    capped = capped_comparison(case, law_arguments, z, u, scale, scale_name, uLaw, zLaw)
    if capped:
        print(f"{name}: {capped}")
    return passed, errors[worst], (z, u, zLaw, uLaw)
