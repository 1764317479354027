"""Read what the tutorials' checks need from an OpenFOAM case: time
directories, uniform or nonuniform internal fields (ascii), and the
`name value;` entries of a parameters dictionary."""

import os
import re


def time_directories(case):
    """Time directories of the case, as (time, path), in increasing time."""
    times = []
    for name in os.listdir(case):
        try:
            times.append((float(name), os.path.join(case, name)))
        except ValueError:
            pass
    return sorted(times)


def latest_time(case):
    times = time_directories(case)
    if not times:
        raise SystemExit(f"{case}: no time directories: has the case been run?")
    return times[-1]


def read_internal_field(path, n_cells=None):
    """Internal field of a volScalarField or volVectorField as a list of
    floats or of tuples; a uniform field needs n_cells."""
    with open(path) as f:
        text = f.read()
    m = re.search(r"internalField\s+uniform\s+(\([^)]*\)|[^;\s]+)\s*;", text)
    if m:
        if n_cells is None:
            raise ValueError(f"{path}: uniform field, give n_cells")
        return [_value(m.group(1))] * n_cells
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if not m:
        raise ValueError(f"{path}: no internalField found")
    count = int(m.group(2))
    body = text[m.end():]
    if m.group(1) == "scalar":
        # up to the list's closing parenthesis: short lists are written on one line, "6(a b ...);"
        values = [float(v) for v in body[:body.index(")")].split()]
    else:
        values = [tuple(float(x) for x in v.split())
                  for v in re.findall(r"\(([^()]*)\)", body)[:count]]
    if len(values) != count:
        raise ValueError(f"{path}: expected {count} values, read {len(values)}")
    return values


def _value(token):
    token = token.strip()
    if token.startswith("("):
        return tuple(float(x) for x in token.strip("()").split())
    return float(token)


def read_parameters(path):
    """The `name value;` entries of a dictionary file: numbers as float, single words as str."""
    params = {}
    with open(path) as f:
        for line in f:
            line = line.split("//")[0]
            m = re.match(r"\s*(\w+)\s+([-+0-9.eE]+)\s*;", line)
            if m:
                params[m.group(1)] = float(m.group(2))
                continue
            m = re.match(r"\s*(\w+)\s+([A-Za-z]\w*)\s*;", line)
            if m and m.group(1) not in ("version", "format", "class", "object"):
                params[m.group(1)] = m.group(2)
    return params


def function_object_series(case, name, file="surfaceFieldValue.dat", column=1):
    """(times, values) of one column of a function object's output,
    postProcessing/<name>/<start time>/<file>: a restarted run's folders
    joined in time (a later start replaces what an earlier one wrote after
    it)."""
    import glob
    files = sorted(glob.glob(os.path.join(case, "postProcessing", name, "*", file)),
                   key=lambda f: float(os.path.basename(os.path.dirname(f))))
    if not files:
        raise SystemExit(f"{case}: no postProcessing/{name} data: has the case been run?")
    t, v = [], []
    for path in files:
        start = float(os.path.basename(os.path.dirname(path)))
        while t and t[-1] > start:
            t.pop()
            v.pop()
        for line in open(path):
            if line.startswith("#"):
                continue
            columns = line.split()
            t.append(float(columns[0]))
            v.append(float(columns[column]))
    return t, v
