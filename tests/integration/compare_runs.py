#!/usr/bin/python3
"""Two runs of the cloud case, grain by grain and step by step.

    compare_runs.py REF RUN TOL_V TOL_X

Asserts |vz_interior(RUN) - vz_interior(REF)| <= TOL_V [m/s] at every common time of
series.csv, and for every particle dump of both (grains_<step>.txt, by grain id) the same
grains with |x(RUN) - x(REF)| <= TOL_X [m] and |v(RUN) - v(REF)| <= TOL_V.
"""
import glob
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../cases/cloud"))
from compare import read_series  # noqa: E402


def grains(path):
    text = open(path).read().split("ITEM: ATOMS")[1].strip().splitlines()[1:]
    return {int(l.split()[0]): [float(v) for v in l.split()[1:]] for l in text}


ref, run, tol_v, tol_x = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
a = {round(float(r["t"]), 9): r for r in read_series(os.path.join(ref, "series.csv"))}
b = {round(float(r["t"]), 9): r for r in read_series(os.path.join(run, "series.csv"))}
common = [t for t in a if t in b]
assert len(common) >= int(os.environ.get("MIN_COMMON_TIMES", 90)), f"only {len(common)} common times"
dv = max(abs(float(a[t]["vz_interior"]) - float(b[t]["vz_interior"])) for t in common)
worst = {"series_dv": dv}
steps = sorted({os.path.basename(p) for p in glob.glob(os.path.join(ref, "grains_*.txt"))} &
               {os.path.basename(p) for p in glob.glob(os.path.join(run, "grains_*.txt"))})
assert steps, "no common particle dumps"
fails = []
for name in steps:
    ga, gb = grains(os.path.join(ref, name)), grains(os.path.join(run, name))
    if set(ga) != set(gb):
        fails.append(f"{name}: grains differ: {len(set(ga) ^ set(gb))} ids in one run only")
        continue
    dx = max(max(abs(p - q) for p, q in zip(ga[i][:3], gb[i][:3])) for i in ga)
    dvg = max(max(abs(p - q) for p, q in zip(ga[i][3:], gb[i][3:])) for i in ga)
    worst[name] = (dx, dvg)
    if dx > tol_x or dvg > tol_v:
        fails.append(f"{name}: max |dx| {dx:.3e} m, max |dv| {dvg:.3e} m/s")
print(f"{run} against {ref}: series max |dvz_interior| {dv:.3e} m/s over {len(common)} times; " +
      "; ".join(f"{k}: |dx| {v[0]:.2e} m, |dv| {v[1]:.2e} m/s" for k, v in worst.items() if k != "series_dv"))
if dv > tol_v:
    fails.append(f"series: max |dvz_interior| {dv:.3e} m/s > {tol_v}")
sys.exit("FAIL: " + "; ".join(fails) if fails else 0)
