"""Summary and figure of bench/churn_traffic.sh: per rank, the traffic per coupling step
(mean and most), its bound and the particles behind it; the figure puts each rank's kB per
step beside the grain count over the run.
   churn_traffic.py CFD_DIR OUT_CSV"""
import csv
import glob
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import plotting  # noqa: E402

cfd, out_csv = sys.argv[1:3]
grains = [(float(r["t"]), int(r["dem_particles"])) for r in csv.DictReader(open(os.path.join(cfd, "coupling_0.csv")))]
ranks = {}
for f in sorted(glob.glob(os.path.join(cfd, "processor*", "exchange_0.csv")), key=lambda p: int(p.split("processor")[-1].split("/")[0])):
    ranks[int(f.split("processor")[-1].split("/")[0])] = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f))]
if not ranks:
    sys.exit(f"ERROR: {cfd}: no processor*/exchange_0.csv (was the run parallel?)")
rows = []
for rank, steps in ranks.items():
    kb = [8e-3 * s["doubles"] for s in steps]
    rows.append(dict(rank=rank, steps=len(steps), neighbours_most=int(max(s["neighbours"] for s in steps)),
                     messages_per_step_most=int(max(s["messages"] for s in steps)),
                     kB_per_step_mean=round(sum(kb) / len(kb), 2), kB_per_step_most=round(max(kb), 2),
                     bound_used_most=round(max((s["doubles"] / s["doubles_bound"]) if s["doubles_bound"] else 0.0
                                               for s in steps), 4),
                     particles_sent_most=int(max(s["particles_sent"] for s in steps)),
                     particles_received_most=int(max(s["particles_received"] for s in steps)),
                     particles_own_most=int(max(s["particles_own"] for s in steps)),
                     steps_beyond_bound=sum(s["doubles"] > s["doubles_bound"] for s in steps)))
with open(out_csv, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
counts = [g for _, g in grains]
print(f"churn_traffic: {len(ranks)} ranks, {len(grains)} coupling steps, grains {counts[0]} -> {max(counts)} -> {counts[-1]}")
for r in rows:
    print(f"  rank {r['rank']}: {r['neighbours_most']} neighbours, {r['kB_per_step_mean']:.1f} kB per step mean, "
          f"{r['kB_per_step_most']:.1f} most ({100 * r['bound_used_most']:.0f} % of the bound at most), "
          f"particles sent {r['particles_sent_most']} / received {r['particles_received_most']} / own "
          f"{r['particles_own_most']} most; steps beyond the bound {r['steps_beyond_bound']}")
print(f"churn_traffic: {out_csv}")
plt = plotting.pyplot()
if plt is not None:
    fig, ax = plt.subplots(figsize=(8, 4))
    for rank, steps in ranks.items():
        ax.plot([s["t"] for s in steps], [8e-3 * s["doubles"] for s in steps], label=f"rank {rank}: kB sent")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("kB sent per coupling step")
    ax2 = ax.twinx()
    ax2.plot([t for t, _ in grains], counts, "k--", label="grains (all ranks)")
    ax2.set_ylabel("grains")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper left")
    ax.set_title(f"Exchange traffic per rank while grains are rained in and drained ({len(ranks)} ranks)")
    fig.tight_layout()
    path = plotting.save(fig, os.path.join(plotting.BENCH_RESULTS, "churn_traffic.png"), dpi=120)
    print(f"churn_traffic: {path}")
