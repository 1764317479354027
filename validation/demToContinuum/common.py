"""Helpers shared by the DEM-to-continuum chains (chute/chain.py, silo/silo.py):
progress with an ETA, commands run at nice 5 with their CPU time, atomic JSON
writes, and the constants of a granularRheologyCoeffs dictionary."""

import json
import os
import re
import resource
import shutil
import subprocess
import sys
import time


class Progress:
    """Steps with a rough cost estimate each; ETA = remaining estimate scaled by the
    measured/estimated ratio of the steps done so far."""

    def __init__(self, steps):
        self.steps = steps  # list of (name, estimate s)
        self.start = time.time()
        self.doneEstimate = 0.0
        self.doneActual = 0.0
        self.index = 0

    def begin(self, name):
        self.t0 = time.time()
        remaining = sum(e for _, e in self.steps[self.index:])
        scale = self.doneActual / self.doneEstimate if self.doneEstimate > 1 else 1.0
        print(f"[{self.index + 1}/{len(self.steps)}] {name}  (elapsed {time.time() - self.start:.0f} s, "
              f"ETA {remaining * scale:.0f} s)", file=sys.stderr, flush=True)

    def end(self, skipped=False):
        estimate = self.steps[self.index][1]
        if not skipped:
            self.doneEstimate += estimate
            self.doneActual += time.time() - self.t0
        self.index += 1


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(command, log=None, cwd=None, env=None):
    """Run a command (nice 5), return its CPU seconds; raise with its log on failure."""
    before = children_cpu()
    with open(log or os.devnull, "w") as out:
        status = subprocess.run(["nice", "-n", "5"] + [str(c) for c in command], stdout=out,
                                stderr=subprocess.STDOUT, cwd=cwd, env=env).returncode
    if status != 0:
        raise RuntimeError(f"{' '.join(map(str, command))} failed with status {status} (log: {log})")
    return children_cpu() - before


def write_json(path, data):
    with open(path + ".tmp", "w") as f:
        json.dump(data, f, indent=1)
    os.replace(path + ".tmp", path)


def read_coefficients(path):
    values = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^(\w+)\s+([-+0-9.eE]+);", line)
            if m:
                values[m.group(1)] = float(m.group(2))
    return values


def openfoam_environment(root):
    """os.environ plus what the project's etc/bashrc sets (OpenFOAM, GRANULAR_PROJECT_DIR = root)."""
    env = dict(os.environ, GRANULAR_PROJECT_DIR=root)
    shell = subprocess.run(["bash", "-c", f". {root}/etc/bashrc >/dev/null 2>&1 && env -0"], env=env,
                           capture_output=True, check=True).stdout
    return dict(item.split("=", 1) for item in shell.decode().split("\0") if "=" in item)


def fresh_case(case, source, ignore=None):
    """The summary.json of a finished case (resume), or None after copying `source` to `case` afresh."""
    done = os.path.join(case, "summary.json")
    if os.path.exists(done):
        return json.load(open(done))
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(source, case, ignore=ignore)
    return None


def time_step_record(*logs):
    """What set the time step of an OpenFOAM run with adjustTimeStep, from its logs (a run in
    stages: each stage's, in order; a missing one is skipped): per step the
    Courant numbers the solver printed before its `deltaT =` line (twoPhaseEulerFoam: `Courant
    Number ... max:` of the mixture flux and `Max Ur Courant Number` of the phases' relative flux;
    interFoam: also `Interface Courant Number`). Returns the number of steps, the mean time step and,
    per kind, the fraction of steps in which it was the largest (the one the step was set from)."""
    patterns = {"Courant": re.compile(r"^Courant Number mean: \S+ max: (\S+)"),
                "Interface Courant": re.compile(r"^Interface Courant Number mean: \S+ max: (\S+)"),
                "Ur Courant": re.compile(r"^Max Ur Courant Number = (\S+)")}
    steps, total, binding, largest = 0, 0.0, {}, {}
    for log in logs:
        if not os.path.exists(log):
            continue
        current = {}
        with open(log) as f:
            for line in f:
                for kind, pattern in patterns.items():
                    m = pattern.match(line)
                    if m:
                        current[kind] = float(m.group(1))
                if line.startswith("deltaT = ") and current:
                    steps += 1
                    total += float(line.split("=")[1])
                    kind = max(current, key=current.get)
                    binding[kind] = binding.get(kind, 0) + 1
                    for k, v in current.items():
                        largest[k] = max(largest.get(k, 0.0), v)
                    current = {}
    return dict(steps=steps, meanDeltaT=total / steps if steps else float("nan"),
                binding={k: v / steps for k, v in binding.items()}, largest=largest)


def execution_times(log):
    """(simulated time, ExecutionTime [s]) of every time step in an OpenFOAM solver's log: the CPU
    time the solver had used when it finished that step."""
    series, t = [], None
    with open(log) as f:
        for line in f:
            if line.startswith("Time = "):
                t = float(line.split("=")[1])
            elif line.startswith("ExecutionTime = ") and t is not None:
                series.append((t, float(line.split()[2])))
                t = None
    return series


def cpu_until(logs, t):
    """The solver CPU [s] until simulated time t over consecutive runs' logs (a run continued from
    its latest write starts its ExecutionTime at zero again)."""
    total = 0.0
    for log in logs:
        series = execution_times(log)
        if not series:
            continue
        reached = [cpu for time_, cpu in series if time_ >= t - 1e-9]
        if reached:
            return total + reached[0]
        total += series[-1][1]
    raise ValueError(f"cpu_until: the runs {logs} end before t = {t:g} s")


def set_entries(path, entries):
    """Set top-level entries `key value;` of an OpenFOAM dictionary in place; each must be there once."""
    text = open(path).read()
    for key, value in entries.items():
        text, n = re.subn(rf"^({key}\s+)[^;]*;", rf"\g<1>{value};", text, flags=re.M)
        assert n == 1, (path, key)
    open(path, "w").write(text)


def cpu_model():
    """The machine's CPU model name, as lscpu prints it."""
    return subprocess.run(["sh", "-c", "lscpu | sed -n 's/^Model name: *//p' | head -1"], capture_output=True,
                          text=True).stdout.strip()


def platform_line():
    """The machine for a report's header: CPU, logical CPUs, load average now."""
    return f"{cpu_model()}, {os.cpu_count()} logical CPUs, load average {os.getloadavg()[0]:.1f}"


def binding_line(record):
    """Which Courant number set the time step (a time_step_record), as `Ur 83 %, Co 17 %`."""
    names = {"Ur Courant": "Ur", "Courant": "Co", "Interface Courant": "interface Co"}
    return ", ".join(f"{names.get(k, k)} {100 * v:.0f} %" for k, v in
                     sorted(record["binding"].items(), key=lambda kv: -kv[1]))
