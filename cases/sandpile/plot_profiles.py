#!/usr/bin/python3
"""Combines the variants: results/profiles.csv, results/summary.json, results/base_stress.png
(the base stress profiles together, like the seed paper's Fig. 2b) and
results/base_stress_total.png (effective against total, the total less its hydrostatic part,
which the legend states).
usage: plot_profiles.py RESULTS_DIR VARIANT..."""
import csv
import json
import os
import sys

sys.path.insert(0, os.environ.get("SOILCFD_TOOLS") or
                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import plotting  # noqa: E402

res, variants = sys.argv[1], sys.argv[2:]
rows, summaries = [], {}
for v in variants:
    rows += list(csv.DictReader(open(os.path.join(res, v, "profile.csv"))))
    summaries[v] = json.load(open(os.path.join(res, v, "summary.json")))
with open(os.path.join(res, "profiles.csv"), "w") as f:
    f.write("variant,r,sigma_zz,pore_excess,pore_hydrostatic,sigma_total\n")
    for r in rows:
        f.write(f"{r['variant']},{r['r']},{r['sigma_zz']},{r['pore_excess']},{r['pore_hydrostatic']},{r['sigma_total']}\n")
json.dump(summaries, open(os.path.join(res, "summary.json"), "w"), indent=2)
print("sandpile: variant        grains  height[mm]  repose[deg]  dip ratio  force CoV  base/weight  wall[s]")
for v, s in summaries.items():
    print(f"sandpile: {v:<13} {s['grains']:>7}  {1e3*s['pile_height']:>9.1f}  {s['angle_of_repose_deg']:>11.1f}"
          f"  {s['dip_ratio']:>9.3f}  {s['contact_force_cov']:>9.3f}  {s['base_force_over_weight']:>11.4f}  {s.get('wall_seconds', 0):>7.1f}")
plt = plotting.pyplot()
if plt is not None:
    smoke = any(json.load(open(os.path.join(res, v, "parameters.json"))).get("smoke") for v in variants)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    styles = {"dry": "C0--", "dry-rolling": "C0-", "wet": "C3--", "wet-rolling": "C3-", "dry-air": "C2:"}
    for v in variants:
        r = [x for x in rows if x["variant"] == v]
        ax.plot([1e3 * float(x["r"]) for x in r], [float(x["sigma_zz"]) for x in r], styles.get(v, "-"),
                marker="o", ms=3, label=f"{v} (dip {summaries[v]['dip_ratio']:.2f})")
    ax.set_xlabel("distance from the pile axis r [mm]")
    ax.set_ylabel("vertical stress on the base sigma_zz [Pa]")
    ax.set_title("Base pressure under the sandpile: dry/wet, without/with rolling resistance", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    plotting.save_figure(fig, os.path.join(res, "base_stress.png"), "sandpile_base_stress.png", smoke=smoke, dpi=130)

    # effective (the grains' contacts) against total (plus the pore water), one plot
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for v in variants:
        r = [x for x in rows if x["variant"] == v]
        rr = [1e3 * float(x["r"]) for x in r]
        ax.plot(rr, [float(x["sigma_zz"]) for x in r], styles.get(v, "-"), lw=1, label=f"{v}: effective")
        hydro = float(r[0]["pore_hydrostatic"]) if r else 0.0
        if hydro:
            ax.plot(rr, [float(x["sigma_total"]) - hydro for x in r], styles.get(v, "-"), lw=2.2, alpha=0.6,
                    label=f"{v}: total less hydrostatic ({hydro:.0f} Pa)")
    ax.set_xlabel("distance from the pile axis r [mm]")
    ax.set_ylabel("vertical stress on the base [Pa]")
    ax.set_title("Base stress: effective (contacts) and total (contacts + pore water)", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    plotting.save_figure(fig, os.path.join(res, "base_stress_total.png"), "sandpile_base_stress_total.png", smoke=smoke, dpi=130)
