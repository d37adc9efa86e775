#!/usr/bin/python3
"""Consolidation on N ranks against 1 rank: the same pore pressures and settlement.

    consolidation_ranks.py REF RUN

Tolerance 2e-5 of the surcharge p0 on every pore-pressure sample (twice the 1e-3 Pa
resolution of pore_pressure.csv) and 1e-6 relative on T50, T90 and the settlement: the
exchange must not change the physics; what is left is the linear solvers' (PCG iterates
depend on the decomposition). Measured on 2 and 4 ranks: T90 5e-9, T50 6e-11.
"""
import csv
import json
import os
import sys

ref, run = sys.argv[1], sys.argv[2]
sa = json.load(open(os.path.join(ref, "summary.json")))
sb = json.load(open(os.path.join(run, "summary.json")))
ua = {(r["t"], r["z"]): float(r["u"]) for r in csv.DictReader(open(os.path.join(ref, "pore_pressure.csv")))}
ub = {(r["t"], r["z"]): float(r["u"]) for r in csv.DictReader(open(os.path.join(run, "pore_pressure.csv")))}
assert set(ua) == set(ub) and len(ua) > 100, (len(ua), len(ub))
du = max(abs(ua[k] - ub[k]) for k in ua)
fails = []
if du > 2e-5 * sa["p0"]:
    fails.append(f"pore pressure differs by {du:.3e} Pa")
for key in ("T50_simulated", "T90_simulated", "settlement_end_simulated"):
    rel = abs(sb[key] - sa[key]) / abs(sa[key])
    print(f"{key}: {sa[key]:.9g} (1 rank) vs {sb[key]:.9g}: relative {rel:.2e}")
    if rel > 1e-6:
        fails.append(f"{key} differs by {rel:.2e}")
print(f"max |u(N ranks) - u(1 rank)| = {du:.3e} Pa over {len(ua)} samples")
sys.exit("FAIL: " + "; ".join(fails) if fails else 0)
