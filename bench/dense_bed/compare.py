#!/usr/bin/env python3
"""Compares the dense scene's soilFoam and DPMFoam runs of bench/dense_bed.sh.

  compare.py OUT [--results CSV]

OUT holds soilfoam_<k>/, dpmfoam_<k>/ (the pairs, in the order they ran) and
soilfoam_every3/ (soilFoam with DPMFoam's CFD step). Per run: wall time per simulated
second and where it went; the pressure drop over the bed (the inlet's mean pressure, the
outlet being at 0, the air's hydrostatic part removed) against the beads' buoyant weight
per area, averaged over the last 40 % of the run; the beads' mean height every 0.01 s.
Between the codes: the wall-time ratio of each pair; the RMS differences of the pressure
drop (over the whole run, per weight per area) and of the mean height. Writes OUT/runs.csv,
OUT/summary.json, the CSV given (one row per run) and bench/results/dense_bed.png.
"""
import csv
import glob
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import foam_results  # noqa: E402
import plotting  # noqa: E402

N, D, RHO_P, RHO_F, G, H = 24750, 2.5e-3, 2526.0, 1.2, 9.81, 0.45
AREA = 0.015 * 0.15
WEIGHT_PER_AREA = N * RHO_P * math.pi / 6 * D ** 3 * G * (1 - RHO_F / RHO_P) / AREA
LATE = 0.6          # the last 40 % of the run is averaged
STEP = 0.01         # both codes write every 0.01 s (every end time, if shorter)


def soilfoam_run(path):
    cfd = os.path.join(path, "CFD")
    log = open(os.path.join(cfd, "log.soilFoam")).read()
    phase = lambda name: float(re.search(r"^\s*" + re.escape(name) + r"\s+([0-9.]+) s", log, re.M).group(1))
    total = phase("total")
    coupling = sum(phase(k) for k in ("locate", "void fraction", "forces", "exchange"))
    dem, fluid = phase("DEM (LIGGGHTS)"), phase("CFD (fluid solve)")
    p = [(r[0], RHO_F * r[1]) for r in foam_results.function_object(cfd, "inletPressure", "surfaceFieldValue.dat")]
    rows = list(csv.DictReader(open(os.path.join(path, "beads.csv"))))
    height = [(float(r["t"]), float(r["z_centre"])) for r in rows]
    m = re.search(r"dt_DEM ([0-9.e+-]+) s x (\d+) steps = deltaT", log)
    dt, every = float(m.group(1)), int(m.group(2))
    return dict(code="soilFoam", every=every, dt=dt, total=total, parts={"DEM (LIGGGHTS)": dem, "fluid solve": fluid,
                "coupling": coupling, "other": total - dem - fluid - coupling}, p=p, height=sample(height),
                beads=int(rows[-1]["beads"]))


def dpmfoam_run(path):
    log = open(os.path.join(path, "log.DPMFoam")).read()
    sub = [int(s) for s in re.findall(r"(\d+) move-collide subCycles", log)]
    prof = open(os.path.join(foam_results.last_time(path), "uniform", "profiling")).read()
    triggers = [dict(re.findall(r"(\w+)\s+\"?([^\";]+)\"?;", b)) for b in re.findall(r"trigger\d+\s*\{([^}]*)\}", prof)]
    time_of = lambda pred: sum(float(t["totalTime"]) for t in triggers if pred(t["description"]))
    total = time_of(lambda s: s == "application::main")
    cloud = time_of(lambda s: s == "cloud::solve")
    fluid = sum(float(t["totalTime"]) for t in triggers
                if t["description"].startswith("fvMatrix::solve") and t.get("parentId") == "4")
    # DPMFoam's p is kinematic and holds the air's hydrostatic part (its g acts on the air)
    p = [(r[0], RHO_F * (r[1] - G * H)) for r in foam_results.function_object(path, "inletPressure", "surfaceFieldValue.dat")]
    height, beads = [], 0
    for tdir in glob.glob(os.path.join(path, "[0-9]*")):
        f = os.path.join(tdir, "lagrangian", "kinematicCloud", "positions")
        if not os.path.exists(f):
            continue
        zs = [float(m.group(1)) for m in re.finditer(r"^\(\S+ \S+ (\S+)\)", open(f).read(), re.M)]
        height.append((float(os.path.basename(tdir)), sum(zs) / len(zs)))
        beads = len(zs)
    return dict(code="DPMFoam", every=None, total=total, parts={"cloud (beads)": cloud, "fluid solve": fluid,
                "other": total - cloud - fluid}, p=p, height=sample(sorted(height)), beads=beads,
                substeps=(min(sub), max(sub), sum(sub) / len(sub)) if sub else None)


def sample(series):
    """The series at the write times, the multiples of STEP (its nearest point within a hundredth of STEP)."""
    out, step = {}, STEP
    for t, v in series:
        k = round(t / step)
        if k > 0 and abs(t - k * step) < 0.01 * step:
            out[k] = v
    return out


def late_mean(p, end):
    vals = [v for t, v in p if t >= LATE * end]
    return sum(vals) / len(vals)


def on_grid(p, end, step=1e-3):
    """P (time, value) averaged in windows of STEP: both codes on one time grid."""
    bins = {}
    for t, v in p:
        bins.setdefault(min(int(t / step), int(round(end / step)) - 1), []).append(v)
    return {k: sum(v) / len(v) for k, v in bins.items()}


def rms_difference(a, b):
    keys = sorted(set(a) & set(b))
    return math.sqrt(sum((a[k] - b[k]) ** 2 for k in keys) / len(keys)) if keys else float("nan")


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        sys.exit("compare.py: usage: compare.py OUT [--results CSV]")
    out, results = args[0], None
    if "--results" in args:
        results = args[args.index("--results") + 1]
    end = float(re.search(r"end=(\S+)", open(os.path.join(out, "settings")).read()).group(1))
    global STEP
    STEP = min(STEP, end)
    runs = []
    for name in sorted(os.listdir(out)):
        path = os.path.join(out, name)
        if not os.path.isfile(os.path.join(path, "done")):
            continue
        run = soilfoam_run(path) if name.startswith("soilfoam") else dpmfoam_run(path)
        run.update(name=name, wall=float(open(os.path.join(path, "done")).read()))
        run["dp_late"] = late_mean(run["p"], end)
        run["dp_error"] = run["dp_late"] / WEIGHT_PER_AREA - 1
        runs.append(run)
    pairs = sorted({int(m.group(1)) for r in runs for m in [re.search(r"_(\d+)$", r["name"])] if m})
    by = {r["name"]: r for r in runs}
    ratios = [by[f"dpmfoam_{k}"]["wall"] / by[f"soilfoam_{k}"]["wall"] for k in pairs
              if f"dpmfoam_{k}" in by and f"soilfoam_{k}" in by]
    soil = [by[f"soilfoam_{k}"] for k in pairs if f"soilfoam_{k}" in by]
    dpm = [by[f"dpmfoam_{k}"] for k in pairs if f"dpmfoam_{k}" in by]
    summary = dict(end_time=end, beads=N, weight_per_area_Pa=WEIGHT_PER_AREA, pairs=len(ratios),
                   wall_ratio_dpmfoam_over_soilfoam=ratios, runs={})
    for r in runs:
        summary["runs"][r["name"]] = dict(code=r["code"], every=r["every"], wall_s=r["wall"],
                                          wall_per_simulated_s=r["wall"] / end, parts_s=r["parts"],
                                          dp_late_Pa=r["dp_late"], dp_error=r["dp_error"], beads=r["beads"],
                                          height_end_m=r["height"].get(max(r["height"]), None) if r["height"] else None,
                                          substeps=r.get("substeps"))
    if soil and dpm:
        a, b = soil[0], dpm[0]
        summary["between_codes"] = dict(
            dp_rms_difference_over_weight=rms_difference(on_grid(a["p"], end), on_grid(b["p"], end)) / WEIGHT_PER_AREA,
            height_rms_difference_m=rms_difference(a["height"], b["height"]))
    if soil and "soilfoam_every3" in by:
        a, c = soil[0], by["soilfoam_every3"]
        summary["cfd_step_30_vs_3"] = dict(
            dp_rms_difference_over_weight=rms_difference(on_grid(a["p"], end), on_grid(c["p"], end)) / WEIGHT_PER_AREA,
            height_rms_difference_m=rms_difference(a["height"], c["height"]), wall_ratio=c["wall"] / a["wall"])
    if soil and "soilfoam_finest" in by:
        a, c = soil[0], by["soilfoam_finest"]
        summary["dem_step_finest"] = dict(
            dem_step_s=c["dt"], dp_rms_difference_over_weight=rms_difference(on_grid(a["p"], end), on_grid(c["p"], end)) / WEIGHT_PER_AREA,
            height_rms_difference_m=rms_difference(a["height"], c["height"]), wall_ratio=c["wall"] / a["wall"],
            dpmfoam_wall_over_this=[d["wall"] / c["wall"] for d in dpm])
    if len(soil) > 1:
        summary["soilfoam_repeat"] = dict(height_rms_difference_m=rms_difference(soil[0]["height"], soil[1]["height"]))
    json.dump(summary, open(os.path.join(out, "summary.json"), "w"), indent=1)

    fields = ["run", "code", "every", "end_s", "wall_s", "wall_per_simulated_s", "dp_late_Pa", "dp_error",
              "height_end_m", "parts"]
    table = [dict(run=r["name"], code=r["code"], every=r["every"] or "", end_s=end, wall_s=r["wall"],
                  wall_per_simulated_s=r["wall"] / end, dp_late_Pa=round(r["dp_late"], 2),
                  dp_error=round(r["dp_error"], 5), height_end_m=summary["runs"][r["name"]]["height_end_m"],
                  parts="; ".join(f"{k} {v:.1f} s" for k, v in r["parts"].items())) for r in runs]
    for path in [os.path.join(out, "runs.csv")] + ([results] if results else []):
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            w.writerows(table)
    print(f"dense_bed: buoyant weight per area {WEIGHT_PER_AREA:.1f} Pa; {end} s per run")
    for r in runs:
        print(f"  {r['name']:16s} {r['wall']:8.1f} s ({r['wall'] / end:7.0f} s per simulated s), pressure drop "
              f"{r['dp_late']:7.1f} Pa ({100 * r['dp_error']:+.2f} % of the weight), "
              + ", ".join(f"{k} {v:.0f} s" for k, v in r["parts"].items()))
    if ratios:
        print("  DPMFoam / soilFoam wall time, pair by pair: " + ", ".join(f"{x:.1f}" for x in ratios))
    for key in ("between_codes", "cfd_step_30_vs_3", "dem_step_finest", "soilfoam_repeat"):
        if key in summary:
            show = lambda v: ", ".join(f"{x:.4g}" for x in v) if isinstance(v, list) else f"{v:.4g}"
            print(f"  {key}: " + ", ".join(f"{k} {show(v)}" for k, v in summary[key].items()))
    plot(runs, end, ratios)


def plot(runs, end, ratios):
    plt = plotting.pyplot()
    if plt is None:
        return
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    style = {"soilFoam": "b", "DPMFoam": "r"}
    for r in runs:
        lab = f"{r['code']}" + (f" (DEM step {1e6 * r['dt']:.2f} us, CFD step {r['every']} of them)" if r["every"]
                                else " (its tutorial's settings)")
        ls = "--" if r["every"] == 3 else (":" if r["name"] == "soilfoam_finest" else "-")
        grid = on_grid(r["p"], end)
        ax[0].plot([(k + 0.5) * 1e-3 for k in sorted(grid)], [grid[k] / WEIGHT_PER_AREA for k in sorted(grid)],
                   style[r["code"]] + ls, lw=0.8, label=lab + ", " + r["name"])
        ks = sorted(r["height"])
        ax[1].plot([STEP * k for k in ks], [1e3 * r["height"][k] for k in ks], style[r["code"]] + ls + ".", lw=0.8, ms=3)
    ax[0].axhline(1.0, color="k", lw=0.6)
    ax[0].set_xlabel("t [s]"); ax[0].set_ylabel("pressure drop / buoyant weight per area"); ax[0].legend(fontsize=6)
    ax[1].set_xlabel("t [s]"); ax[1].set_ylabel("beads' mean height [mm]")
    names = [r["name"] for r in runs]
    bottom = [0.0] * len(runs)
    colours = {"DEM (LIGGGHTS)": "tab:blue", "cloud (beads)": "tab:red", "fluid solve": "tab:green",
               "coupling": "tab:orange", "other": "tab:gray"}
    for part in colours:   # shares of each run's own total (the totals differ 20-fold)
        vals = [100 * r["parts"].get(part, 0.0) / r["total"] for r in runs]
        ax[2].bar(range(len(runs)), vals, bottom=bottom, color=colours[part], label=part)
        bottom = [b + v for b, v in zip(bottom, vals)]
    for k, r in enumerate(runs):
        ax[2].text(k, 101, f"{r['wall'] / end:.0f}", ha="center", va="bottom", fontsize=7)
    ax[2].set_ylim(0, 112)
    ax[2].set_xticks(range(len(runs))); ax[2].set_xticklabels(names, rotation=30, fontsize=7)
    ax[2].set_ylabel("share of the run [%] (on top: wall s per simulated s)"); ax[2].legend(fontsize=6, loc="lower right")
    if ratios:
        ax[2].set_title("DPMFoam / soilFoam: " + ", ".join(f"{x:.1f}" for x in ratios), fontsize=9)
    fig.suptitle(f"dense scene (OpenFOAM's Goldschmidt tutorial, {N} beads, {end} s)", fontsize=10)
    fig.tight_layout()
    plotting.save(fig, os.path.join(plotting.BENCH_RESULTS, "dense_bed.png"), dpi=120)


if __name__ == "__main__":
    main()
