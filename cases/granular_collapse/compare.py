#!/usr/bin/env python3
"""Granular collapse: loose against dense, each fluid against dry, and both against Rondon,
Pouliquen & Aussillous (2011), point by point.

    compare.py RESULTS_DIR RUN... [--check]

RUN is <packing>_<fluid> (loose_viscous, dense_dry, ...), each a folder of RESULTS_DIR with
its collapse.json (analyse.py). Writes RESULTS_DIR/comparison.json, comparison.csv,
point_by_point.csv (each wet run's front over L_i and base pore pressure over P' at the
experiment's sample times, at the same t / sqrt(H0 / g), against the experiment's) and
comparison.png (front and base pore pressure of every run, in the units of the column);
--doc copies them into the documentation (docs/img, docs/granular_collapse).

The experiment's figures (docs/developer/research/rondon2011.md, read off their L(t) and
P(t) figure, 225 um glass beads in a 12 mPa s water-Ucon mixture, loose phi 0.55 and dense
0.60, aspect ratio about 0.8):
  - run-out (L_f - L_i) / L_i: loose 2.07, dense 0.70; dense over loose 0.34;
  - final length L_f dense over loose: 0.57;
  - time to 90 % of the run-out: loose 1.2 s, dense 5 s, dense over loose 4.2;
  - base excess pore pressure: loose peak +143 Pa = +0.37 P', dense -125 Pa = -0.34 P'
    (P' = phi (rho_p - rho_f) g H0), the dense plateau -0.14 P' while the front creeps.
--check: exit 1 unless, in each fluid run with both columns, the dense column's base pore
pressure is negative on average over the run (the skeleton dilates to flow and sucks fluid
in) and below the loose column's, and the dense run-out is shorter than the loose one. (The
loose column's own sign is not asserted: below about 1000 grains its early suction, as the
gate face fails, can outweigh its later contraction; the default's is in the docs.)
"""
import argparse
import csv
import json
import math
import os
import shutil
import sys

sys.path.insert(0, os.environ.get("SOILCFD_TOOLS", os.path.join(os.path.dirname(__file__), "../../tools")))
import plotting  # noqa: E402

RONDON = {
    "runout_over_Li": {"loose": 2.07, "dense": 0.70},
    "t90_s": {"loose": 1.2, "dense": 5.0},
    "peak_over_P_prime": {"loose": 0.37, "dense": -0.34},
    "dense_plateau_over_P_prime": -0.14,
    "final_length_dense_over_loose": 0.57,
    "phi0": {"loose": 0.55, "dense": 0.60},
}

# Their L(t) and P(t), read off the figure (rondon2011.md, section 4: L to 0.1 cm, P to 5 Pa),
# in the columns' units: t over sqrt(H0 / g) (H0 4.8 cm loose, 4.2 cm dense), L over the
# initial length, P over P' (388 Pa loose, 371 Pa dense).
RONDON_T_IN = {"loose": math.sqrt(0.048 / 9.81), "dense": math.sqrt(0.042 / 9.81)}
RONDON_FRONT = {  # t [s], L [cm]
    "loose": ([0, 0.6, 1.25, 1.9, 2.5, 3.2, 3.9, 4.5, 5.2, 5.8],
              [6.9, 16.3, 19.7, 20.3, 20.7, 20.9, 21.1, 21.15, 21.15, 21.15]),
    "dense": ([0, 0.6, 1.25, 1.9, 2.5, 3.2, 3.9, 4.5, 5.2, 5.8, 6.3, 8, 10],
              [7.1, 8.75, 8.4, 9.25, 9.55, 9.8, 10.5, 11.15, 11.5, 11.7, 12.0, 12.05, 12.05])}
RONDON_PRESSURE = {  # t [s], P [Pa]
    "loose": ([1, 2, 3, 4.5, 6, 7, 8, 10, 12, 15, 20, 25, 30],
              [132, 143, 125, 105, 81, 64, 50, 37, 20, 6, 0, 0, 0]),
    "dense": ([1, 2, 3, 4.5, 6, 7, 8, 10, 12, 15, 20, 25, 30],
              [-125, -64, -51, -52, -53, -57, -47, -29, -19, -19, -9, -7, 0])}
RONDON_P_PRIME = {"loose": 388.0, "dense": 371.0}

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("results")
ap.add_argument("runs", nargs="+")
ap.add_argument("--check", action="store_true")
ap.add_argument("--doc", action="store_true",
                help="also copy the figure to docs/img/granular_collapse.png and the tables to docs/granular_collapse/")
args = ap.parse_args()
runs = {}
for r in args.runs:
    path = os.path.join(args.results, r, "collapse.json")
    if not os.path.exists(path):
        raise SystemExit("compare.py: %s is missing (analyse.py writes it)" % path)
    runs[r] = json.load(open(path))
fluids = sorted({r.split("_", 1)[1] for r in runs})


def ratio(a, b):
    return a / b if a is not None and b not in (None, 0) else None




def groups(c):
    """The groups that govern the collapse (docs/developer/research/rondon2011.md, section 5):
    the aspect ratio, the Stokes number of the grains and the ratio of the drainage time to
    the inertial time, Pi_D = T_dr / sqrt(H0 / g), with T_dr = eta H0 / (k (rho_p - rho_f) g)
    and k from Carman-Kozeny at phi0."""
    P = json.load(open(os.path.join(args.results, "%s_%s" % (c["packing"], c["fluid"]), "parameters.json")))
    out = {"aspect_ratio": c["aspect_ratio"], "H0_over_d": c["H0"] / P["d"]}
    if P["nu"] > 0:
        eta, drho = P["nu"] * P["rho_f"], P["rho_p"] - P["rho_f"]
        k = P["d"] ** 2 * (1 - c["phi0"]) ** 3 / (180 * c["phi0"] ** 2)
        out["stokes"] = math.sqrt(P["rho_p"] * drho * P["g"] * P["d"] ** 3) / (18 * math.sqrt(2) * eta)
        out["drainage_time_s"] = eta * c["H0"] / (k * drho * P["g"])
        out["Pi_D"] = out["drainage_time_s"] / c["t_inertial"]
    return out


comparison = {"runs": runs, "rondon2011": RONDON, "pairs": {},
              "groups": {r: groups(c) for r, c in runs.items()},
              "groups_rondon2011": {"loose": {"aspect_ratio": 0.8, "H0_over_d": 213, "stokes": 0.067, "Pi_D": 6.6e3},
                                    "dense": {"aspect_ratio": 0.7, "H0_over_d": 187, "stokes": 0.067, "Pi_D": 1.05e4}}}
rows = []
for f in fluids:
    lo, de = runs.get("loose_" + f), runs.get("dense_" + f)
    for c in (lo, de):
        if c is None:
            continue
        ref = RONDON["peak_over_P_prime"][c["packing"]]
        rows.append({"run": "%s_%s" % (c["packing"], f), "phi0": c["phi0"], "phi0_rondon": RONDON["phi0"][c["packing"]],
                     "aspect_ratio": c["aspect_ratio"], "runout_over_Li": c["runout_over_Li"],
                     "runout_over_Li_rondon": RONDON["runout_over_Li"][c["packing"]],
                     "t90_over_t_inertial": c["t90_over_t_inertial"],
                     "peak_over_P_prime": c["pressure"]["peak_over_P_prime"] if c["pressure"] else None,
                     "peak_over_P_prime_rondon": ref if f != "dry" else None,
                     "front_speed_end_over_L0_per_t_in": c["front_speed_last_10pc_over_L0_per_t_inertial"],
                     "stokes": comparison["groups"]["%s_%s" % (c["packing"], f)].get("stokes"),
                     "Pi_D": comparison["groups"]["%s_%s" % (c["packing"], f)].get("Pi_D")})
    if lo and de:
        comparison["pairs"][f] = {
            "runout_dense_over_loose": ratio(de["runout"], lo["runout"]), "runout_dense_over_loose_rondon":
                RONDON["runout_over_Li"]["dense"] / RONDON["runout_over_Li"]["loose"],
            "final_length_dense_over_loose": ratio(de["front_final"], lo["front_final"]),
            "final_length_dense_over_loose_rondon": RONDON["final_length_dense_over_loose"],
            "t90_dense_over_loose": ratio(de["t90"], lo["t90"]), "t90_dense_over_loose_rondon":
                RONDON["t90_s"]["dense"] / RONDON["t90_s"]["loose"],
            "final_height_dense_over_loose": ratio(de["height_final"], lo["height_final"]),
        }


def point_by_point(r, c):
    """The run's front (over L_i) and averaged base pore pressure (over P') at the
    experiment's sample times, taken at the same t / sqrt(H0 / g), against its values."""
    with open(os.path.join(args.results, r, "collapse.csv")) as fh:
        data = list(csv.DictReader(fh))
    t = [float(x["t_s"]) / c["t_inertial"] for x in data]
    front = [float(x["front_m"]) / c["front_start"] for x in data]
    pres = [float(x["p_over_P_prime"]) for x in data]
    out = []
    for what, (ts, ys), scale, model in (("front_over_Li", RONDON_FRONT[c["packing"]], None, front),
                                         ("p_over_P_prime", RONDON_PRESSURE[c["packing"]], RONDON_P_PRIME[c["packing"]], pres)):
        if what == "p_over_P_prime" and not c["pressure"]:
            continue
        for te, ye in zip(ts, ys):
            tt = te / RONDON_T_IN[c["packing"]]
            if tt > t[-1] or tt == 0:
                continue
            k = min(range(len(t)), key=lambda j: abs(t[j] - tt))
            exp = ye / scale if scale else ye / ys[0]
            out.append({"run": r, "quantity": what, "t_over_t_in": tt, "experiment": exp, "model": model[k],
                        "difference": model[k] - exp})
    return out


points = [row for r, c in runs.items() if c["fluid"] != "dry" for row in point_by_point(r, c)]
comparison["point_by_point"] = points
with open(os.path.join(args.results, "point_by_point.csv"), "w", newline="") as fh:
    w = csv.DictWriter(fh, fieldnames=["run", "quantity", "t_over_t_in", "experiment", "model", "difference"])
    w.writeheader()
    for row in points:
        w.writerow({k: ("%.4g" % v if isinstance(v, float) else v) for k, v in row.items()})
with open(os.path.join(args.results, "comparison.json"), "w") as fh:
    json.dump(comparison, fh, indent=1)
with open(os.path.join(args.results, "comparison.csv"), "w", newline="") as fh:
    w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
    w.writeheader()
    for row in rows:
        w.writerow({k: ("%.4g" % v if isinstance(v, float) else ("" if v is None else v)) for k, v in row.items()})

for row in rows:
    print("granular_collapse: %-14s phi0 %.3f (Rondon %.2f)  run-out/L_i %.2f (Rondon %.2f)  t90/t_in %s  p peak/P' %s (Rondon %s)" % (
        row["run"], row["phi0"], row["phi0_rondon"], row["runout_over_Li"], row["runout_over_Li_rondon"],
        "%.1f" % row["t90_over_t_inertial"] if row["t90_over_t_inertial"] is not None else "-",
        "%+.2f" % row["peak_over_P_prime"] if row["peak_over_P_prime"] is not None else "-",
        "%+.2f" % row["peak_over_P_prime_rondon"] if row["peak_over_P_prime_rondon"] is not None else "-"))
for f, pr in comparison["pairs"].items():
    print("granular_collapse: %s: " % f + ", ".join(
        "%s %s (Rondon %.2f)" % (name, "%.2f" % pr[k] if pr[k] is not None else "-", pr[k + "_rondon"])
        for name, k in (("run-out dense/loose", "runout_dense_over_loose"),
                        ("final length", "final_length_dense_over_loose"), ("t90", "t90_dense_over_loose"))))

# --- figure: fronts and base pressures in the column's units ------------------------------
plt = plotting.pyplot()
fig, ax = plt.subplots(1, 3, figsize=(17, 4.5))
styles = {"viscous": "-", "water": "--", "dry": ":"}
colours = {"loose": "tab:red", "dense": "tab:blue"}
for r, c in runs.items():
    with open(os.path.join(args.results, r, "collapse.csv")) as fh:
        data = list(csv.DictReader(fh))
    t = [float(x["t_s"]) / c["t_inertial"] for x in data]
    ax[0].plot(t, [float(x["front_m"]) / c["front_start"] for x in data], styles[c["fluid"]], color=colours[c["packing"]], label=r)
    if c["pressure"]:
        ax[1].plot(t, [float(x["p_over_P_prime"]) for x in data], styles[c["fluid"]], color=colours[c["packing"]], label=r)
    with open(os.path.join(args.results, r, "deposit.csv")) as fh:
        dep = list(csv.DictReader(fh))
    ax[2].plot([float(x["x_m"]) / c["L0"] for x in dep], [float(x["h_end_m"]) / c["H0"] for x in dep],
               styles[c["fluid"]], color=colours[c["packing"]], label=r)
for packing in ("loose", "dense"):
    t, L = RONDON_FRONT[packing]
    ax[0].plot([x / RONDON_T_IN[packing] for x in t], [y / L[0] for y in L], "o", ms=4, mfc="none",
               color=colours[packing], label="Rondon et al. 2011, " + packing)
    t, P = RONDON_PRESSURE[packing]
    ax[1].plot([x / RONDON_T_IN[packing] for x in t], [y / RONDON_P_PRIME[packing] for y in P], "o", ms=4,
               mfc="none", color=colours[packing], label="Rondon et al. 2011, " + packing)
ax[0].set_xlabel("t / sqrt(H0 / g)")
ax[0].set_xlim(0, max(c["t_end"] / c["t_inertial"] for c in runs.values()))
ax[0].set_ylabel("front L / L_i")
ax[0].set_title("front (circles: the experiment)")
ax[0].legend(fontsize=7)
ax[1].axhline(0, color="k", lw=0.5)
ax[1].set_xlabel("t / sqrt(H0 / g)")
ax[1].set_xlim(0, max(c["t_end"] / c["t_inertial"] for c in runs.values()))
ax[1].set_ylabel("base excess pore pressure / P'")
ax[1].set_title("on the floor at x = L0 / 3 (circles: the experiment)")
ax[1].legend(fontsize=7)
ax[2].set_xlabel("x / L0")
ax[2].set_ylabel("final deposit h / H0")
ax[2].set_title("h: the grains' volume per length over phi0 T")
ax[2].set_xlim(0, 1 + 1.3 * max(max(c["runout_over_Li"] for c in runs.values()), RONDON["runout_over_Li"]["loose"]))
ax[2].legend(fontsize=7)
fig.tight_layout()
plotting.save(fig, os.path.join(args.results, "comparison.png"))
if args.doc:
    docs = os.path.join(plotting.ROOT, "docs")
    os.makedirs(os.path.join(docs, "granular_collapse"), exist_ok=True)
    shutil.copy(os.path.join(args.results, "comparison.png"), os.path.join(docs, "img", "granular_collapse.png"))
    for name in ("comparison.json", "comparison.csv", "point_by_point.csv"):
        shutil.copy(os.path.join(args.results, name), os.path.join(docs, "granular_collapse", name))

if args.check:
    bad = []
    if not any(("loose_" + f) in runs and ("dense_" + f) in runs for f in fluids if f != "dry"):
        print("CHECK FAILED: no fluid run has both a loose and a dense column to compare (runs: %s)" % ", ".join(runs))
        sys.exit(1)
    for f in fluids:
        lo, de = runs.get("loose_" + f), runs.get("dense_" + f)
        if not (lo and de) or f == "dry":
            continue
        pl, pd = lo["pressure"]["run_mean_over_P_prime"], de["pressure"]["run_mean_over_P_prime"]
        if not pd < 0:
            bad.append("%s: the dense column's mean base pore pressure is %+.3f P', not negative" % (f, pd))
        if not pl > pd:
            bad.append("%s: the loose column's mean base pore pressure %+.3f P' is not above the dense one's %+.3f P'" % (f, pl, pd))
        if not de["runout"] < lo["runout"]:
            bad.append("%s: the dense run-out %.1f mm is not shorter than the loose %.1f mm" % (f, 1e3 * de["runout"], 1e3 * lo["runout"]))
    if bad:
        print("CHECK FAILED: " + "; ".join(bad))
        sys.exit(1)
    print("CHECK passed: the dense column's base pore pressure negative on average and below the loose one's, its run-out shorter")
