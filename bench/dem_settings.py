"""Tables and figure of bench/dem_settings.sh: per case and variant, the fastest run of each
time and the median over the rounds of the variant's time over the current settings' in
the same round (runs of one round are minutes apart, so drifts of the machine cancel).
   dem_settings.py RUNS_CSV OUT_CSV OUT_PNG"""
import csv
import os
import statistics
import sys

sys.path.insert(0, os.environ.get("SOILCFD_TOOLS", os.path.join(os.path.dirname(__file__), "..", "tools")))
import plotting  # noqa: E402

runs_csv, out_csv, out_png = sys.argv[1:4]
runs = {}
for row in csv.DictReader(open(runs_csv)):
    cpu = float(row["cpu_s"]) if row.get("cpu_s") else float("nan")   # not in the first version's runs
    runs.setdefault(row["scene"], {}).setdefault(row["variant"], {})[int(row["round"])] = (
        float(row["wall_s"]), float(row["liggghts_s"]), cpu)

rows = []
for scene, by_variant in runs.items():
    current = by_variant.get("current", {})
    for variant, by_round in by_variant.items():
        paired = [r for r in by_round if r in current]
        ratio = lambda k: (statistics.median(by_round[r][k] / current[r][k] for r in paired)
                           if paired and all(current[r][k] > 0 for r in paired) else float("nan"))
        # (a NaN, from a run without a processor time, makes its ratio NaN)
        rows.append(dict(case=scene, variant=variant, rounds=len(by_round),
                         wall_min_s=min(r[0] for r in by_round.values()),
                         liggghts_min_s=min(r[1] for r in by_round.values()),
                         cpu_min_s=min(r[2] for r in by_round.values()),
                         wall_ratio=round(ratio(0), 4), liggghts_ratio=round(ratio(1), 4),
                         cpu_ratio=round(ratio(2), 4)))
with open(out_csv, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
print(f"{'case':18s} {'variant':12s} {'rounds':>6s} {'wall[s]':>8s} {'cpu[s]':>8s} {'LIGGGHTS[s]':>11s} "
      f"{'wall/cur':>8s} {'cpu/cur':>8s} {'LIGGGHTS/cur':>12s}")
for r in rows:
    print(f"{r['case']:18s} {r['variant']:12s} {r['rounds']:6d} {r['wall_min_s']:8.2f} {r['cpu_min_s']:8.2f} "
          f"{r['liggghts_min_s']:11.3f} {r['wall_ratio']:8.3f} {r['cpu_ratio']:8.3f} {r['liggghts_ratio']:12.3f}")
print(f"dem_settings: {out_csv}")

plt = plotting.pyplot()
if plt is not None:
    scenes = list(runs)
    variants = [v for v in dict.fromkeys(r["variant"] for r in rows) if v != "current"]
    fig, axes = plt.subplots(3, 1, figsize=(11, 9), sharex=True)
    width = 0.8 / max(1, len(variants))
    for ax, key, label in ((axes[0], "liggghts_ratio", "LIGGGHTS' loops"),
                           (axes[1], "cpu_ratio", "whole case, processor time"),
                           (axes[2], "wall_ratio", "whole case, wall time")):
        for j, v in enumerate(variants):
            ys = [next((r[key] for r in rows if r["case"] == s and r["variant"] == v), float("nan"))
                  for s in scenes]
            ax.bar([i + (j - (len(variants) - 1) / 2) * width for i in range(len(scenes))], ys,
                   width, label=v)
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_ylabel(f"time / current\n{label}")
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(ncol=4, fontsize=8)
    axes[2].set_xticks(range(len(scenes)))
    axes[2].set_xticklabels(scenes, rotation=20, fontsize=8)
    axes[0].set_title("LIGGGHTS' own settings per case: median over rounds of time / current settings")
    fig.tight_layout()
    plotting.save(fig, out_png)
    print(f"dem_settings: {out_png}")
