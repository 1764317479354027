"""Pieces shared by validation/lammps/compare.py and
validation/benchmarks/benchmark.py: the contact parameters both engines get,
the machine description and atomic writing of a report."""
import math
import os
import subprocess

RESTITUTION = 0.7
KT_RATIO = 2.0 / 7.0
DT_FRACTION = 50.0


def contact_parameters(restitution=RESTITUTION, dt_fraction=DT_FRACTION):
    """gamma_n, dt and t_c for k_n = 1, m = pi/6 (d = rho_s = 1), m_eff = m/2,
    computed here independently of both engines."""
    meff = math.pi / 12.0
    a = -math.log(restitution)
    gamma_n = 2.0 * a * math.sqrt(1.0 / meff) / math.sqrt(math.pi ** 2 + a * a)
    # Check against the paper's formula e = exp(-g pi / sqrt(4k/m - g^2)).
    e = math.exp(-gamma_n * math.pi / math.sqrt(4.0 / meff - gamma_n ** 2))
    assert abs(e - restitution) < 1e-12
    t_c = math.pi / math.sqrt(1.0 / meff - 0.25 * gamma_n ** 2)
    return gamma_n, t_c / dt_fraction, t_c


def machine():
    out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((l.split(":", 1)[1].strip() for l in out.splitlines() if l.startswith("Model name")), "?")
    return (f"{model}, {os.cpu_count()} logical CPUs, load average {os.getloadavg()[0]:.1f} "
            "(machine shared with other jobs)")


def publish(text, path):
    """Print the report and write it atomically (temp file + rename), making
    its folder if needed."""
    print(text)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
