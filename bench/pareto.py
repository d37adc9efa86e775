#!/usr/bin/python3
"""Run time against error with the Pareto front marked.

    pareto.py CSV PNG

Error = the larger of |terminal velocity error| and the RMS velocity error over the
water phase (both relative to v_t): a run is only as good as its worse figure. A run is on
the Pareto front when no other run is both faster (soilFoam's own wall time) and more
accurate. Prints the front and the cheapest run within 1 %.
"""
import csv
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
for r in rows:
    r["t"] = float(r["soilfoam_s"])
    r["err"] = max(abs(float(r["terminal_error"])), abs(float(r["rms_error"])))
front = [r for r in rows if not any(o["t"] <= r["t"] and o["err"] <= r["err"] and (o["t"] < r["t"] or o["err"] < r["err"]) for o in rows)]
front.sort(key=lambda r: r["t"])
label = lambda r: f"every {r['every']}, cells {r['cell_d']} d, dt {r['dt_dem']}, {r['void_fraction']}, implicit {r['implicit']}"
print("Pareto front (soilFoam s, error):")
for r in front:
    print(f"  {r['t']:7.2f} s  {100 * r['err']:6.2f} %  {label(r)}")
ok = [r for r in rows if r["err"] <= 0.01]
if ok:
    best = min(ok, key=lambda r: r["t"])
    print(f"cheapest within 1 %: {best['t']:.2f} s, {100 * best['err']:.2f} %: {label(best)}")
else:
    print("no run within 1 %")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for vf, mk in (("centre", "o"), ("divided", "s")):
        pts = [r for r in rows if r["void_fraction"] == vf]
        ax.scatter([r["t"] for r in pts], [100 * r["err"] for r in pts], marker=mk, c="0.6", label=vf)
    ax.plot([r["t"] for r in front], [100 * r["err"] for r in front], "k-o", ms=4, label="Pareto front")
    for r in front:
        ax.annotate(f"e{r['every']} c{r['cell_d']}", (r["t"], 100 * r["err"]), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.axhline(1.0, color="r", lw=0.8, ls=":", label="1 %")
    ax.set_xscale("log"); ax.set_yscale("log")
    ax.set_xlabel("soilFoam wall time [s]")
    ax.set_ylabel("error: max(|v_t error|, RMS velocity error) [% of v_t]")
    ax.set_title("settling: run time against error (e = DEM steps per CFD step, c = cell/d)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)
except ImportError:
    pass
