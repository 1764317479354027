#!/usr/bin/python3
"""validation/demToContinuum/silo: the observed order and the extrapolation of W
through three meshes of unequal ratios, on W(h) = W_inf + a h^p built here with
known p and W_inf; changes that are not monotone give no order."""
import importlib.util
import os
import sys

root = sys.argv[1]
spec = importlib.util.spec_from_file_location(
    "silo", os.path.join(root, "validation", "demToContinuum", "silo", "silo.py"))
silo = importlib.util.module_from_spec(spec)
spec.loader.exec_module(silo)

failures = []
for p in (0.5, 1.0, 1.7, 3.0):
    for a in (-0.3, 0.2):  # W rising or falling as the mesh is refined
        h = (1.0, 2.0 / 3.0, 0.5)
        W = [1.5 + a * x ** p for x in h]
        got = silo.observed_order(h, W)
        if got is None or abs(got - p) > 1e-6:
            failures.append(f"p = {p}, a = {a}: observed order {got}")
            continue
        Winf = W[2] + (W[2] - W[1]) / ((h[1] / h[2]) ** got - 1)
        if abs(Winf - 1.5) > 1e-6:
            failures.append(f"p = {p}, a = {a}: W_inf {Winf} against 1.5")
for W in ((1.0, 1.2, 1.1), (1.0, 1.0, 1.1)):  # oscillating, or no change between the coarse two
    if silo.observed_order((1.0, 2.0 / 3.0, 0.5), W) is not None:
        failures.append(f"W = {W}: an order where the changes are not monotone")
# the changes growing faster than any positive order allows at these ratios
if silo.observed_order((1.0, 2.0 / 3.0, 0.5), (1.0, 1.1, 1.3)) is not None:
    failures.append("W = (1.0, 1.1, 1.3): an order for a diverging sequence")
print("\n".join(failures) or "PASS: observed order and extrapolation recovered at p = 0.5-3, None where not monotone")
sys.exit(1 if failures else 0)
