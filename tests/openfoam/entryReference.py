#!/usr/bin/python3
"""The entry tables of the library's headers (the reference users read)
against what the code does (tests/openfoam/entryReference.sh):

- ChialvoSunSundaresan.H: the table's entries are exactly the ones the model
  accepts (it lists them when it refuses an unknown one); every numeric range
  is enforced on each finite side: a value just outside (at an open bound,
  below or above a closed one) is refused with an error naming the entry and
  the same bound; every word entry refuses another word; every required entry
  is required; with none of the optional entries the start-up report prints
  the table's defaults. The same for the model's second table, the nonLocal
  sub-dictionary's (its defaults from the start-up report of its required
  entries alone, initialFluidity without and with a fluidity file).
- diffusionCorrectors.H, diffusionNumberLimit.H: the same for their numeric
  ranges and required entries (their messages say "it must be > b", ">= b"
  or "in (a, b]").
- fluxVelocity.H, bodyAcceleration.H: their required entries are required.

The model runs simpleFoam on the shear cell (one iteration), the others
interFoam on the plug channel (stopped at its first step); each refusal
costs one start of the solver. Usage: entryReference.py <work folder>."""

import math
import os
import re
import shutil
import subprocess
import sys

project = os.environ["GRANULAR_PROJECT_DIR"]
work = sys.argv[1]
failures = []
INTERVAL = re.compile(r"^([\[(])\s*([^,]+?)\s*,\s*([^\])]+?)\s*([\])])$")


def table(header, index=0):
    """Rows of the header's index-th \\table ... \\endtable as dicts keyed by the column names."""
    text = open(os.path.join(project, header)).read()
    bodies = re.findall(r"\\table\n(.*?)\\endtable", text, re.S)
    if len(bodies) <= index:
        failures.append(f"{header}: no table number {index + 1} (it has {len(bodies)})")
        return []
    lines = [l.strip() for l in bodies[index].splitlines() if l.strip()]
    columns = [c.strip() for c in lines[0].split("|")]
    rows = []
    for line in lines[1:]:
        cells = [c.strip() for c in line.split("|")]
        if len(cells) != len(columns):
            failures.append(f"{header}: row '{line}' has {len(cells)} columns, not {len(columns)}")
            continue
        rows.append(dict(zip(columns, cells)))
    return rows


def foam_dictionary(path, entry, *args):
    return subprocess.run(["foamDictionary", "-entry", entry, *args, path], capture_output=True, text=True)


def outside_values(row, defaults, integer):
    """(value, side, bound, closed) just outside each finite side of the row's
    interval; symbolic bounds (nuMin) take that entry's default."""
    m = INTERVAL.match(row["Range"])
    if not m:
        return []
    values = []
    for side, bracket, bound in (("lower", m.group(1), m.group(2)), ("upper", m.group(4), m.group(3))):
        if bound == "inf":
            continue
        b = float(defaults.get(bound, bound))
        closed = bracket in "[]"
        step = 1 if integer else max(1e-3 * abs(b), 1e-3)
        value = b if not closed else (b - step if side == "lower" else b + step)
        values.append((int(value) if integer else value, side, b, closed))
    return values


def printed_bound(message, side):
    """The bound the message's allowed range gives on that side, and whether closed."""
    m = re.search(r"allowed range is ([\[(][^,]+, [^\])]+[\])])", message)
    if not m:
        return None
    i = INTERVAL.match(m.group(1))
    bound = i.group(2) if side == "lower" else i.group(3)
    closed = (i.group(1) if side == "lower" else i.group(4)) in "[]"
    return (math.inf if bound == "inf" else float(bound)), closed


def phrase(row, defaults):
    """The function objects' wording of the row's range: "> b", ">= b" or "in (a, b]"."""
    m = INTERVAL.match(row["Range"])
    if m.group(3) == "inf":
        return (">= " if m.group(1) == "[" else "> ") + m.group(2)
    return "in " + row["Range"]


def run(solver, case, log):
    with open(os.path.join(case, log), "w") as out:
        result = subprocess.run([solver], cwd=case, stdout=out, stderr=subprocess.STDOUT)
    return result.returncode, open(os.path.join(case, log)).read()


def expect_refusal(solver, case, what, needles):
    code, text = run(solver, case, "log.refused")
    if code == 0:
        failures.append(f"{what}: accepted")
        return None
    missing = [n for n in needles if n not in text]
    if missing:
        failures.append(f"{what}: refused, but the message lacks {missing}: "
                        + " ".join(l.strip() for l in text.splitlines() if "rror" in l or "ntry" in l)[:300])
        return None
    print(f"ok: {what}")
    return text


def copy(source, name):
    path = os.path.join(work, name)
    if os.path.exists(path):
        shutil.rmtree(path)
    shutil.copytree(os.path.join(project, source), path, symlinks=True)
    subprocess.run(["./Allclean"], cwd=path, check=True, capture_output=True)
    return path


# ---------------------------------------------------------------- the model
MODEL = "src/OpenFOAM/viscosityModels/ChialvoSunSundaresan/ChialvoSunSundaresan.H"
rows = table(MODEL)
entries = {r["Property"]: r for r in rows}
defaults = {r["Property"]: r["Default value"] for r in rows}

case = copy("tutorials/shearCell", "model")
tp = os.path.join(case, "constant", "transportProperties")
subprocess.run("cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1", shell=True, cwd=case, check=True)
foam_dictionary(os.path.join(case, "system", "controlDict"), "endTime", "-set", "1")
COEFFS = "ChialvoSunSundaresanCoeffs"
# The minimal dictionary: the required entries, mu and rho (simpleFoam has no phase rho).
foam_dictionary(tp, COEFFS, "-set", "{ d 1e-3; rhoS 2500; k 7e7; rho 1500; mu 0.5; nuMax 10; }")
shutil.copy(tp, tp + ".minimal")


def with_entry(name, value):
    shutil.copy(tp + ".minimal", tp)
    foam_dictionary(tp, f"{COEFFS}/{name}", "-set", str(value)).check_returncode()


# The defaults: the start-up report of the minimal dictionary.
shutil.copy(tp + ".minimal", tp)
code, report = run("simpleFoam", case, "log.defaults")
if code != 0:
    failures.append("the minimal dictionary did not run: " + report[-500:])
printed = {
    "alphaInert": r"alphaInert (\S+?),", "alphaInt": r"alphaInt (\S+)\n", "I0": r"I0 (\S+?),",
    "alpha1": r"alpha1 (\S+?),", "beta1": r"beta1 (\S+?),", "gammaHat0": r"gammaHat0 (\S+?),",
    "alpha2": r"alpha2 (\S+?),", "beta2": r"beta2 (\S+)\n", "exponentQS": r"exponentQS (\S+?),",
    "exponentInt": r"exponentInt (\S+?),", "exponentInert": r"exponentInert (\S+)\n",
    "pressureRelaxation": r"relaxed by (\S+) per time step", "gammaDotMin": r"gammaDot >= (\S+) 1/s",
    "nuMin": r"1/s, (\S+) <= nu <=", "pMin": r"pressure >= (\S+) Pa \(pMin\)",
    "normalStressRatio": r"normalStressRatio (\S+): p is", "capForm": r"capForm (\w+):",
    "regularisation": r"regularisation (wellPosed|paper): below", "p": r"pressure field (\S+) \(",
}
blend = "pressure law above phiC: pQS + pInt (the paper's)" in report  # blendExponent 1, denseBlend 0
for name, pattern in printed.items():
    m = re.search(pattern, report)
    want = defaults[name]
    if not m:
        failures.append(f"default of {name}: not in the start-up report")
    elif (m.group(1) != want) if not re.match(r"^[-+0-9.e]+$", want) else \
            abs(float(m.group(1)) - float(want)) > 1e-6 * abs(float(want)):
        failures.append(f"default of {name}: the table says {want}, the model uses {m.group(1)}")
if not (blend and defaults["blendExponent"] == "1" and defaults["denseBlend"] == "0"):
    failures.append("defaults of blendExponent/denseBlend: the report does not show the paper's blend")
if "(softness off)" in report or defaults["softness"] != "on":
    failures.append("default of softness: not on")
print(f"ok: {len(printed) + 3} defaults of the table in the start-up report (writeFields, alphaDense: not printed)")

def check_table(rows, defaults, set_entry, remove_entry, unknown, unknown_needle, scope=None,
                switch_needles=None):
    """A dictionary's header table against the model: an unknown entry is refused and the message lists
    exactly the table's entries; a value just outside each range is refused with the table's bound; a
    switch refuses 'bogus' naming its values; a required entry's absence is refused. set_entry(name,
    value) writes the minimal dictionary with the entry (name None: none), remove_entry(name) the
    minimal one without it; scope: the sub-dictionary's name in the messages (None: the Coeffs);
    switch_needles(name, words): what the refusal of 'bogus' must contain."""
    label = f"{scope}: " if scope else ""
    entries = {r["Property"] for r in rows}
    set_entry(*unknown)
    text = expect_refusal("simpleFoam", case, f"{label}an unknown entry ({unknown[0]})", [unknown_needle])
    if text:
        dictionary = re.escape(scope) if scope else r"\S+"
        listed = re.search(rf"the entries of {dictionary} are ([^\n]*)", text)
        accepted = set(listed.group(1).split()) if listed else set()
        if accepted != entries:
            failures.append(f"{scope + ' ' if scope else ''}entries: the model accepts {sorted(accepted - entries)} "
                            f"beyond the table, the table has {sorted(entries - accepted)} beyond the model")
        else:
            print(f"ok: the model accepts exactly the {scope + ' ' if scope else ''}table's {len(entries)} entries")
    for row in rows:
        name = row["Property"]
        for value, side, bound, closed in outside_values(row, defaults, integer=False):
            set_entry(name, value)
            text = expect_refusal("simpleFoam", case, f"{label}{name} = {value:g} ({side} bound of {row['Range']})",
                                  [f"Entry '{name}'"])
            if text:
                got = printed_bound(text, side)
                if got != (bound, closed):
                    failures.append(f"{label}{name} = {value:g}: the message's {side} bound is {got}, the table's "
                                    f"{(bound, closed)}")
        words = [w.strip() for w in row["Range"].split(",")]
        if not INTERVAL.match(row["Range"]) and len(words) > 1:
            set_entry(name, "bogus")
            expect_refusal("simpleFoam", case, f"{label}{name} bogus (allowed: {row['Range']})",
                           switch_needles(name, words))
        if row["Required"] == "yes":
            remove_entry(name)
            expect_refusal("simpleFoam", case, f"{label}{name} missing", [f"Missing entry '{name}'"])


def without_entry(name):
    shutil.copy(tp + ".minimal", tp)
    foam_dictionary(tp, f"{COEFFS}/{name}", "-remove")


# Exactly the table's entries are accepted, and each is checked against its row.
check_table(rows, defaults, with_entry, without_entry, ("nuMaxx", 10), "Unknown entry 'nuMaxx'",
            # a switch on/off: OpenFOAM's own message, naming the entry in the file's scope
            switch_needles=lambda name, words: [f"{COEFFS}.{name} at line"] if words == ["on", "off"]
            else [f"Entry '{name}'"] + words)
with_entry("p", "pressure")
expect_refusal("simpleFoam", case, "p pressure (no such field)", ["Entry 'p' = pressure: no such pressure field"])

# ------------------------------------------- the model's nonLocal sub-dictionary
# Its own table (the header's second): the same checks inside
# ChialvoSunSundaresanCoeffs/nonLocal, from a minimal sub-dictionary of its
# required entries (the shear cell gets a solver for the fluidity).
nonLocalRows = table(MODEL, 1)
nonLocalEntries = {r["Property"]: r for r in nonLocalRows}
nonLocalDefaults = {r["Property"]: r["Default value"] for r in nonLocalRows}
SUB = f"{COEFFS}/nonLocal"
fvSolution = os.path.join(case, "system", "fvSolution")
text = open(fvSolution).read()
open(fvSolution, "w").write(text.replace("solvers\n{", 'solvers\n{\n    "fluidity.*" { solver PBiCGStab; preconditioner DILU; '
                                         'tolerance 1e-12; relTol 0; }', 1))
minimal = "{ " + " ".join(f"{r['Property']} {dict(amplitude=1, timeScale=5e-3).get(r['Property'], 1)};"
                          for r in nonLocalRows if r["Required"] == "yes") + " }"


def with_sub_entry(name, value):
    shutil.copy(tp + ".minimal", tp)
    foam_dictionary(tp, SUB, "-set", minimal).check_returncode()
    if name is not None:
        foam_dictionary(tp, f"{SUB}/{name}", "-set", str(value)).check_returncode()


if not nonLocalRows or "amplitude" not in nonLocalEntries:
    failures.append(f"{MODEL}: the second table is not the nonLocal sub-dictionary's (no amplitude row)")
else:
    # The defaults: the start-up report of the minimal sub-dictionary, without a fluidity file (the
    # table's initialFluidity default: local) and with one (read).
    with_sub_entry(None, None)
    code, report = run("simpleFoam", case, "log.nonLocalDefaults")
    m = re.search(r"mixed \(Robin\) patches g = l_b dg/dn, l_b (\S+) m", report)
    if code != 0 or not m:
        failures.append("nonLocal: the minimal sub-dictionary did not run or print its report: " + report[-500:])
    else:
        got = float(m.group(1)) / 1e-3  # l_b in m over d = 1 mm: baseLength
        want = float(nonLocalDefaults.get("baseLength", "nan"))
        if not abs(got - want) <= 1e-9:
            failures.append(f"nonLocal: default of baseLength: the table says {want:g}, the model uses {got:g}")
        m = re.search(r"the local model's nu where alpha < (\S+) \(materialFraction\)", report)
        want = float(nonLocalDefaults.get("materialFraction", "nan"))
        if not m or not abs(float(m.group(1)) - want) <= 1e-12:
            failures.append(f"nonLocal: default of materialFraction: the table says {want:g}, the report "
                            f"{m.group(1) if m else 'does not say'}")
        # restingAmplitude 0 (off): the report names no A_rest; alone, on, it prints the default I_A.
        want = float(nonLocalDefaults.get("restingAmplitude", "nan"))
        if want != 0 or "A_rest" in report:
            failures.append(f"nonLocal: default of restingAmplitude: the table says {want:g}, the report "
                            f"{'names an A_rest' if 'A_rest' in report else 'none'}")
        with_sub_entry("restingAmplitude", 2)
        code, dependent = run("simpleFoam", case, "log.nonLocalDefaultsResting")
        m = re.search(r"A_rest 2 at rest \(I_A (\S+)\)", dependent)
        want = float(nonLocalDefaults.get("amplitudeInertialNumber", "nan"))
        if code != 0 or not m or not abs(float(m.group(1)) - want) <= 1e-12:
            failures.append(f"nonLocal: default of amplitudeInertialNumber: the table says {want:g}, the report "
                            f"{m.group(1) if m else 'does not say: ' + dependent[-300:]}")
        want = nonLocalDefaults.get("initialFluidity", "")
        if want != "read if the file exists, else local":
            failures.append(f"nonLocal: default of initialFluidity: the table says '{want}', the test knows "
                            "'read if the file exists, else local'")
        elif "initial fluidity from the local model's viscosity" not in report:
            failures.append("nonLocal: default of initialFluidity without a fluidity file: not local")
        else:
            field = os.path.join(case, "0", "fluidity.nu")
            with open(field, "w") as f:
                f.write('FoamFile { version 2.0; format ascii; class volScalarField; object fluidity.nu; }\n'
                        'dimensions [0 0 -1 0 0 0 0];\ninternalField uniform 1;\n'
                        'boundaryField { "(bottom|top)" { type zeroGradient; } "(inlet|outlet)" { type cyclic; } '
                        'frontAndBack { type empty; } }\n')
            code, withFile = run("simpleFoam", case, "log.nonLocalDefaultsRead")
            os.remove(field)
            if code != 0 or "initial fluidity read" not in withFile:
                failures.append("nonLocal: default of initialFluidity with a fluidity file: not read: "
                                + withFile[-400:])
            else:
                print("ok: nonLocal defaults of the table in the start-up report (baseLength, materialFraction, "
                      "restingAmplitude, amplitudeInertialNumber; initialFluidity without and with a fluidity file)")

    def without_sub_entry(name):
        with_sub_entry(None, None)
        foam_dictionary(tp, f"{SUB}/{name}", "-remove")

    check_table(nonLocalRows, nonLocalDefaults, with_sub_entry, without_sub_entry, ("amplitudee", 1),
                "Unknown entry 'amplitudee' in nonLocal", scope="nonLocal",
                switch_needles=lambda name, words: [f"Entry '{name}' = bogus"] + words)
shutil.copy(tp + ".minimal", tp)

# ------------------------------------------------- fvOptions, function objects
channel = copy("tests/openfoam/cases/plugChannel", "channel")
subprocess.run("cp -r 0.orig 0 && foamDictionary -entry nCells -set 8 constant/caseParameters > /dev/null && "
               "blockMesh > log.blockMesh 2>&1", shell=True, cwd=channel, check=True)
control = os.path.join(channel, "system", "controlDict")
fvOptions = os.path.join(channel, "system", "fvOptions")
foam_dictionary(control, "endTime", "-set", "1e-5")  # one step, should an entry be accepted
for path in (control, fvOptions):
    shutil.copy(path, path + ".good")
FUNCTIONS = {
    "diffusionCorrectors": ("src/OpenFOAM/functionObjects/diffusionCorrectors/diffusionCorrectors.H", "nu nu1;",
                            {"minCorrectors", "maxCorrectors"}, {"minCorrectors": "2"}),  # the case's nCorrectors
    "diffusionNumberLimit": ("src/OpenFOAM/functionObjects/diffusionNumberLimit/diffusionNumberLimit.H",
                             "nu nu1; maxDiffusionNumber 4;", set(), {}),
}
for kind, (header, base, integers, symbols) in FUNCTIONS.items():
    for row in table(header):
        name = row["Property"]

        def function(entries):
            shutil.copy(control + ".good", control)
            foam_dictionary(control, "functions", "-set",
                            f'{{ check {{ type {kind}; libs ("libgranularRheologyFoam.so"); {entries} }} }}'
                            ).check_returncode()
        for value, side, bound, closed in outside_values(row, symbols, name in integers):
            function(f"{base} {name} {value};")
            expect_refusal("interFoam", channel, f"{kind}: {name} = {value:g} ({side} bound of {row['Range']})",
                           [f"{name} = {value:g} is out of range: it must be {phrase(row, symbols)}"])
        if row["Required"] == "yes" and name != "type":
            function("".join(e + ";" for e in base.split(";") if e.split() and e.split()[0] != name))
            expect_refusal("interFoam", channel, f"{kind}: {name} missing", [f"'{name}'"])
shutil.copy(control + ".good", control)

OPTIONS = {"fluxVelocity": ("src/OpenFOAM/fvOptions/fluxVelocity/fluxVelocity.H", "fields (U);"),
           "bodyAcceleration": ("src/OpenFOAM/fvOptions/bodyAcceleration/bodyAcceleration.H",
                                "fields (U); acceleration (1 0 0);")}
for kind, (header, base) in OPTIONS.items():
    for row in table(header):
        name = row["Property"]
        if row["Required"] == "yes" and name != "type":
            shutil.copy(fvOptions + ".good", fvOptions)
            kept = "".join(e + ";" for e in base.split(";") if e.split() and e.split()[0] != name)
            foam_dictionary(fvOptions, "check", "-set", f"{{ type {kind}; {kept} }}").check_returncode()
            expect_refusal("interFoam", channel, f"{kind}: {name} missing", [f"'{name}'"])
    shutil.copy(fvOptions + ".good", fvOptions)
    foam_dictionary(fvOptions, "check", "-set", f"{{ type {kind}; {base.replace('(U)', '(U U)')} }}"
                    ).check_returncode()
    expect_refusal("interFoam", channel, f"{kind}: two fields", ["Entry 'fields' must name one velocity field"])

if failures:
    print("\n".join("FAIL: " + f for f in failures), file=sys.stderr)
    sys.exit(1)
print("entryReference: the headers' tables agree with the code")
