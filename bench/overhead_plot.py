#!/usr/bin/python3
"""The figure of bench/overhead.sh: per scene, DEM only + CFD only beside each coupled run
(its DEM share, with the fix, and the rest: the fluid solve and the mapping), labelled with
the overhead, coupled / (DEM only + CFD only) - 1.

    overhead_plot.py CSV PNG      (CSV: bench/results/overhead.csv)
"""
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))
import plotting  # noqa: E402

SCENES = (("cloud, n = 0.9", 0.9), ("packing, n = 0.4764", 0.4764))


def main(csv_path, png):
    plt = plotting.pyplot()
    if plt is None:
        return
    rows = list(csv.DictReader(open(csv_path)))
    fig, axes = plt.subplots(1, len(SCENES), figsize=(9, 4))
    for ax, (title, porosity) in zip(axes, SCENES):
        group = [r for r in rows if abs(float(r["porosity"]) - porosity) < 1e-6]
        if not group:
            ax.set_visible(False)
            continue
        dem_only, cfd_only = float(group[0]["dem_only_loop_s"]), float(group[0]["cfd_s"])
        ax.bar(0, dem_only, color="0.55", label="DEM only")
        ax.bar(0, cfd_only, bottom=dem_only, color="0.8", label="CFD only")
        labels = ["DEM only +\nCFD only"]
        for x, r in enumerate(group, start=1):
            total, dem = float(r["coupled_total_s"]), float(r["coupled_dem_s"])
            ax.bar(x, dem, color="tab:blue", label="coupled: DEM with the fix" if x == 1 else None)
            ax.bar(x, total - dem, bottom=dem, color="tab:orange",
                   label="coupled: fluid solve, mapping, rest" if x == 1 else None)
            ax.text(x, total, f"{100 * float(r['overhead']):+.1f} %", ha="center", va="bottom", fontsize=8)
            labels.append("coupled,\n" + r["integrator"])
        ax.set_xticks(range(len(labels)))
        ax.set_xticklabels(labels, fontsize=7)
        ax.set_title(f"{title}, {group[0]['grains']} grains", fontsize=9)
        ax.set_ylabel("wall time, fastest of the repeats [s]")
        ax.set_ylim(0, 1.15 * max(float(r["coupled_total_s"]) for r in group))
        ax.legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    plotting.save(fig, png, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
