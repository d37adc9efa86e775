#!/usr/bin/env python3
"""Collects bench/parallel_efficiency.sh's runs and models the coupling at scale.

  parallel_model.py OUT REPEAT RESULTS

Per scene: the fastest coupled run (soilFoam's total) and the fastest LIGGGHTS-alone run
(its loop time) on 1 and 2 ranks, their speed-ups and the ratio of the two (the coupling's
own parallel efficiency; the goal is >= 0.95). The 2-rank coupled run's own figures, per
coupling step and rank: the coupling's work (the fix's drag at every DEM step, locate, void
fraction, forces, exchange: the breakdown's phases), the neighbour messages and bytes (the 'exchange:' lines). The model
of the coupling's time per coupling step at P ranks, weak scaling at the 2-rank run's
grains per rank, 3D cuts (each rank up to 26 neighbours: 6 faces carry the bytes measured
across the one face of the 2-rank cut, every neighbour the measured messages per
neighbour) and the coupling's own reductions (5 per coupling step: the neighbourhood flag,
the conservation check, the rates' two, the census'), each a tree of log2(P) latencies:
    t(P) = work + 26 m alpha + 6 b / beta + 5 ceil(log2 P) alpha
with alpha = 2 us and beta = 10 GB/s (an InfiniBand cluster; assumptions, not measured).
Writes RESULTS/parallel_efficiency.csv, RESULTS/parallel_model.csv, bench/results/parallel_efficiency.png.
"""
import csv
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import plotting  # noqa: E402

ALPHA, BETA, REDUCTIONS, NEIGHBOURS, FACES = 2e-6, 10e9, 5, 26, 6


def coupled(path):
    log = open(os.path.join(path, "coupled", "run", "CFD", "log.soilFoam")).read()
    phase = lambda name: float(re.search(r"^\s*" + re.escape(name) + r"\s+([0-9.]+) s", log, re.M).group(1))
    traffic = [tuple(map(float, m)) for m in re.findall(
        r"exchange: (\d+) neighbour ranks, \d+ neighbourhood updates, ([0-9.e+-]+) messages and ([0-9.e+-]+) kB sent per step",
        log)]
    fix = float(re.search(r"the fix's drag at every step ([0-9.]+) s", log).group(1))
    return dict(total=phase("total"), work=fix + sum(phase(k) for k in ("locate", "void fraction", "forces", "exchange")),
                steps=int(re.search(r"Coupled (\d+) CFD steps", log).group(1)), traffic=traffic)


def dem_alone(path):
    return float(re.findall(r"Loop time of ([0-9.e+-]+)", open(os.path.join(path, "demonly", "log.liggghts")).read())[-1])


def main():
    out, repeat, results = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    rows, model = [], []
    for scene in ("cloud", "packing"):
        best = {}
        for np_ in (1, 2):
            runs = [os.path.join(out, f"{scene}-np{np_}-rep{r}") for r in range(1, repeat + 1)]
            c = [coupled(p) for p in runs]
            best[np_] = dict(coupled=min(c, key=lambda x: x["total"]), dem=min(dem_alone(p) for p in runs),
                             spread=max(x["total"] for x in c) / min(x["total"] for x in c) - 1)
        s_c = best[1]["coupled"]["total"] / best[2]["coupled"]["total"]
        s_d = best[1]["dem"] / best[2]["dem"]
        two = best[2]["coupled"]
        steps = max(two["steps"], 1)
        messages = max((t[1] for t in two["traffic"]), default=0.0)
        kbytes = max((t[2] for t in two["traffic"]), default=0.0)
        neighbours = max((t[0] for t in two["traffic"]), default=1.0) or 1.0
        work = two["work"] / steps
        rows.append(dict(scene=scene, repeats=repeat, coupled_1_s=best[1]["coupled"]["total"],
                         coupled_2_s=two["total"], liggghts_1_s=best[1]["dem"], liggghts_2_s=best[2]["dem"],
                         speedup_coupled=round(s_c, 4), speedup_liggghts=round(s_d, 4),
                         efficiency_ratio=round(s_c / s_d, 4), coupling_work_per_step_s=work,
                         messages_per_step_rank=messages, kB_per_step_rank=kbytes,
                         spread_1=round(best[1]["spread"], 3), spread_2=round(best[2]["spread"], 3)))
        per_neighbour = messages / neighbours
        for p in (2, 16, 128, 1024):
            comm = NEIGHBOURS * per_neighbour * ALPHA + FACES * kbytes * 1e3 / BETA + \
                REDUCTIONS * math.ceil(math.log2(p)) * ALPHA
            model.append(dict(scene=scene, ranks=p, work_s=work, network_s=comm, total_s=work + comm,
                              network_share=round(comm / (work + comm), 4)))
    with open(os.path.join(results, "parallel_efficiency.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader(); w.writerows(rows)
    with open(os.path.join(results, "parallel_model.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(model[0]))
        w.writeheader(); w.writerows(model)
    for r in rows:
        print(f"{r['scene']:8s} coupled {r['coupled_1_s']:.2f} -> {r['coupled_2_s']:.2f} s (x{r['speedup_coupled']:.3f}), "
              f"LIGGGHTS alone {r['liggghts_1_s']:.2f} -> {r['liggghts_2_s']:.2f} s (x{r['speedup_liggghts']:.3f}): "
              f"ratio {r['efficiency_ratio']:.3f}; coupling work {1e3 * r['coupling_work_per_step_s']:.2f} ms per step, "
              f"{r['messages_per_step_rank']:.1f} messages and {r['kB_per_step_rank']:.0f} kB per step per rank")
    for m in model:
        print(f"  model {m['scene']:8s} P = {m['ranks']:5d}: work {1e3 * m['work_s']:.2f} ms + network "
              f"{1e3 * m['network_s']:.3f} ms per coupling step ({100 * m['network_share']:.1f} %)")
    plt = plotting.pyplot()
    if plt is None:
        return
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    x = range(len(rows))
    ax[0].bar([k - 0.2 for k in x], [r["speedup_coupled"] for r in rows], 0.4, label="coupled")
    ax[0].bar([k + 0.2 for k in x], [r["speedup_liggghts"] for r in rows], 0.4, label="LIGGGHTS alone")
    ax[0].set_xticks(list(x)); ax[0].set_xticklabels([f"{r['scene']}\nratio {r['efficiency_ratio']:.3f}" for r in rows])
    ax[0].set_ylabel("speed-up, 2 ranks against 1"); ax[0].legend(fontsize=8)
    for scene, mk in (("cloud", "o-"), ("packing", "s-")):
        m = [r for r in model if r["scene"] == scene]
        ax[1].plot([r["ranks"] for r in m], [1e3 * r["total_s"] for r in m], mk, label=f"{scene}: work + network")
        ax[1].plot([r["ranks"] for r in m], [1e3 * r["network_s"] for r in m], mk.replace("-", "--"), label=f"{scene}: network")
    ax[1].set_xscale("log", base=2); ax[1].set_yscale("log")
    ax[1].set_xlabel("ranks (weak scaling; model)"); ax[1].set_ylabel("coupling's time per coupling step [ms]")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    plotting.save(fig, os.path.join(plotting.BENCH_RESULTS, "parallel_efficiency.png"), dpi=120)


if __name__ == "__main__":
    main()
