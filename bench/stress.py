#!/usr/bin/python3
"""Numerical stability stress suite (issue 6): each scene pushed past what it resolves.

    bench/stress.py            -> bench/results/stress.csv, bench/results/stress.png (the map)
    bench/stress.py --only 'A|B'  runs whose "scenario: variant" starts with A or B (rows replaced)

Smoke sizes (settling: 5 cm of water, 0.4 s; consolidation: 50 spheres, 0.2 s), about
6 min. The viscosity variants (nu x10, x40) stand for finer sand (tau_eff ~ d^2/nu at the
same contacts): their consolidation is 10-40x slower than the smoke's 0.2 s, so only their
stability is a figure, not their error against Terzaghi.

For each run: stable or not, from soilFoam's coupling log (coupling_*.csv, one row per CFD
step) -- no NaN or infinity; no energy growth without a source (the particles' kinetic
energy never above the work gravity and the load can do on them); porosity in (0, 1] in
every cell at every step -- the run-time guards that spoke, and the error against the
analytical solution where there is one (settling: terminal velocity and RMS over the water
phase; consolidation: T50, T90 and the pore-pressure deviation against Terzaghi).
"""
import csv
import glob
import json
import math
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import plotting  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
OUT = os.path.join(HERE, "results", "stress")
CSV = os.path.join(HERE, "results", "stress.csv")
PNG = os.path.join(plotting.BENCH_RESULTS, "stress.png")   # the figure of the documentation

S = "settling"
C = "consolidation"
# (scenario, variant, case, Allrun options)
RUNS = [
    ("density ratio", "1.05", S, ["--rho-p", "1050", "--end", "1.2"]),
    ("density ratio", "1.5", S, ["--rho-p", "1500", "--end", "0.6"]),
    ("density ratio", "2.65", S, ["--rho-p", "2650"]),
    ("density ratio", "8", S, ["--rho-p", "8000", "--no-smoke", "--end", "0.5"]),
    ("fine sand packed", "dt_c/tau 2.6 (water, every 100)", C, []),
    ("fine sand packed", "dt_c/tau 26 (every 1000)", C, ["--every", "1000"]),
    ("fine sand packed", "dt_c/tau 100 (every 4000)", C, ["--every", "4000"]),
    ("fine sand packed", "dt_c/tau 26 (nu x10)", C, ["--nu", "1e-5"]),
    ("fine sand packed", "dt_c/tau 100 (nu x40)", C, ["--nu", "4e-5"]),
    ("fine sand packed", "dt_c/tau 100, continuity no", C, ["--nu", "4e-5", "--continuity", "no"]),
    ("fine sand packed", "dt_c/tau 5, continuity no", C, ["--every", "200", "--continuity", "no"]),
    ("fine sand packed", "dt_c/tau 100, explicit", C, ["--nu", "4e-5", "--implicit", "no"]),
    ("fine sand packed", "dt_c/tau 260, explicit", C, ["--nu", "1e-4", "--implicit", "no"]),
    ("cells < 2 d", "1.5 d centre", S, ["--cell", "1.5"]),
    ("cells < 2 d", "1.5 d divided", S, ["--cell", "1.5", "--void-fraction", "divided"]),
    ("cells < 2 d", "1 d centre", S, ["--cell", "1"]),
    ("cells < 2 d", "1 d divided", S, ["--cell", "1", "--void-fraction", "divided"]),
    ("fast water entry", "3.1 m/s", S, ["--drop", "0.5", "--no-smoke"]),
    ("fast water entry", "6.3 m/s", S, ["--drop", "2.0", "--no-smoke"]),
    ("fast water entry", "6.3 m/s adaptive", S, ["--drop", "2.0", "--no-smoke", "--adaptive", "10,1000"]),
    ("cells crossed per step", "15 (every 1000, cells 2 d)", S, ["--drop", "0.5", "--no-smoke", "--every", "1000", "--cell", "2"]),
    ("cells crossed per step", "same, adaptive", S, ["--drop", "0.5", "--no-smoke", "--cell", "2", "--adaptive", "10,1000"]),
    ("porosity near packing", "centre, cells 1 x 1 x 1.25 d", C, ["--void-fraction", "centre"]),
    ("porosity near packing", "divided, cells 1 x 1 x 1.25 d", C, ["--void-fraction", "divided"]),
]


def coupling_rows(run_dir):
    rows = []
    for f in sorted(glob.glob(os.path.join(run_dir, "**", "coupling_*.csv"), recursive=True)):
        if "permeability" in f:
            continue
        rows += list(csv.DictReader(open(f)))
    return rows


def energy_bound(case, p):
    """Work gravity (and the surcharge) can do on the particles, from parameters.json."""
    g = p.get("g", 9.81)
    m = p["rho_p"] * math.pi * p["d"] ** 3 / 6
    if case == S:
        return m * g * p["z_release"]
    height = p["N"] * p["d"] * 1.5
    return p["N"] * m * g * height + p["p0"] * p["A"] * height


def assess(case, res, log):
    p = json.load(open(os.path.join(res, "parameters.json")))
    rows = coupling_rows(res)
    out = {"steps": len(rows)}
    text = open(log, errors="replace").read()
    bad = lambda x: not math.isfinite(x)
    vals = [float(v) for r in rows for k, v in r.items() if k not in ("limit",) and v not in ("", None)]
    out["nan"] = any(bad(v) for v in vals) or bool(re.search(r"\bnan\b", text, re.I))
    ke = [float(r["kinetic_energy"]) for r in rows]
    bound = energy_bound(case, p)
    out["ke_max_over_bound"] = max(ke) / bound if ke else float("nan")
    out["energy_ok"] = bool(ke) and max(ke) <= 1.05 * bound
    nmin = min(float(r["min_porosity"]) for r in rows) if rows else float("nan")
    nmax = max(float(r["max_porosity"]) for r in rows) if rows else float("nan")
    out["porosity_min"], out["porosity_max"] = nmin, nmax
    out["porosity_ok"] = 0 < nmin and nmax <= 1 + 1e-12
    ratios = [float(r["steps"]) * p["dt_dem"] / float(r["tau_eff"]) for r in rows if float(r["tau_eff"]) > 0]
    out["dtc_over_tau_max"] = max(ratios) if ratios else float("nan")
    out["courant_max"] = max(float(r["particle_courant"]) for r in rows) if rows else float("nan")
    guards = sorted(set(re.findall(r"coupling guard: (.+?) over its limit", text)))
    if "explicit drag is unstable" in text:
        guards.append("explicit drag (fix)")
    out["guards"] = "; ".join(guards)
    out["clamped"] = "fuller than minPorosity" in text
    sfile = os.path.join(res, "summary.json")
    s = json.load(open(sfile)) if os.path.exists(sfile) else {}
    if case == S and s:
        out["error"] = f"v_t {100 * s['terminal_velocity_rel_error']:+.2f} %, RMS {100 * s['velocity_rms_error_over_vt']:.2f} %"
    elif case == C and s:
        def pct(k):
            x = s.get(k)
            return f"{100 * x:+.1f} %" if isinstance(x, (int, float)) and math.isfinite(x) else "n/a"
        out["error"] = f"T50 {pct('T50_rel_error')}, T90 {pct('T90_rel_error')}, dev {s.get('max_dev_u_over_u0_Tv_ge_0.1', float('nan')):.3f}"
    else:
        out["error"] = "no result"
    out["stable"] = (not out["nan"]) and out["energy_ok"] and out["porosity_ok"] and len(rows) > 0
    return out


def main():
    only = sys.argv[sys.argv.index("--only") + 1].split("|") if "--only" in sys.argv else []
    os.makedirs(OUT, exist_ok=True)
    results = []
    for scen, var, case, opts in RUNS:
        if only and not any(f"{scen}: {var}".startswith(o) for o in only):
            continue
        tag = re.sub(r"[^A-Za-z0-9]+", "_", f"{scen}_{var}").strip("_")
        res = os.path.join(OUT, tag)
        # a scene that needs the full geometry says --no-smoke
        size = [] if "--no-smoke" in opts else ["--smoke"]
        cmd = [os.path.join(ROOT, "cases", case, "Allrun")] + size + ["--out", res] + [o for o in opts if o != "--no-smoke"]
        t0 = time.time()
        with open(res + ".log", "w") as f:
            rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT)
        wall = time.time() - t0
        sub = "run/CFD" if case == S else "run/consolidation/CFD"
        log = os.path.join(res, sub, "log.soilFoam")
        r = {"scenario": scen, "variant": var, "case": case, "options": " ".join(opts), "exit": rc,
             "wall_s": round(wall, 1)}
        if os.path.exists(os.path.join(res, "parameters.json")) and os.path.exists(log):
            r.update(assess(case, res, log))
        else:
            # the run stopped: say why (the solver's or LIGGGHTS' own message)
            # the stage's solver log and the Allrun's own (a later stage may be the one that failed)
            # errors="replace": LIGGGHTS may print bytes of its own memory after an error
            text = "".join(open(f, errors="replace").read() for f in (log, res + ".log") if os.path.exists(f))
            why = [w for w in re.findall(r"ERROR: (?:fix \S+ all couple/soil[^:]*: )?(.+)", text)
                   if not w.startswith("soilFoam did not finish")]
            if any("Did not assign all atoms" in w for w in why):
                why = ["particles outside the box when the next stage read them (they had blown up)"]
            rows = coupling_rows(res)
            guards = sorted(set(re.findall(r"coupling guard at t = [0-9.e+-]+ s: (.+?) [0-9.e+-]+ >", text)))
            if "explicit drag is unstable" in text:
                guards.append("explicit drag (fix)")
            if not why and "sigFpe" in text:
                why = ["floating-point exception in the fluid solve (the particles had blown up)"]
            r.update({"stable": False, "nan": None, "energy_ok": None, "porosity_ok": None, "steps": len(rows),
                      "error": "stopped: " + (why[-1][:90] if why else "see " + res + ".log"),
                      "guards": "; ".join(guards)})
        results.append(r)
        print(f"{scen:24s} {var:32s} {'stable' if r['stable'] else 'UNSTABLE':8s} {r['error']}"
              f"{'  guards: ' + r['guards'] if r.get('guards') else ''}", flush=True)
    keys = ["scenario", "variant", "case", "options", "stable", "exit", "nan", "energy_ok", "ke_max_over_bound",
            "porosity_ok", "porosity_min", "porosity_max", "dtc_over_tau_max", "courant_max", "clamped", "guards",
            "error", "steps", "wall_s"]
    if only and os.path.exists(CSV):
        # re-ran some scenarios: keep the others' rows, in the suite's order
        new = {(r["scenario"], r["variant"]): r for r in results}
        old = {(r["scenario"], r["variant"]): r for r in csv.DictReader(open(CSV))}
        for r in old.values():
            for k in ("stable", "nan", "energy_ok", "porosity_ok", "clamped"):
                r[k] = None if r.get(k) in ("", "None", None) else r[k] == "True"
        results = [new.get((sc, va)) or old.get((sc, va)) for sc, va, _, _ in RUNS]
        results = [r for r in results if r]
    with open(CSV, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(results)
    plot(results)


def plot(results):
    plt = plotting.pyplot()
    if plt is None:
        return
    cols = ["stable", "no NaN", "energy", "porosity", "guard spoke"]
    fig, ax = plt.subplots(figsize=(16, 0.36 * len(results) + 1.2))
    for i, r in enumerate(results):
        y = len(results) - 1 - i
        nan = r.get("nan")
        cells = [r["stable"], None if nan is None else not nan, r.get("energy_ok"), r.get("porosity_ok")]
        for j, ok in enumerate(cells):  # None: the run stopped before it could be judged
            ax.add_patch(plt.Rectangle((j, y), 0.95, 0.9, color="0.85" if ok is None else "tab:green" if ok else "tab:red"))
        ax.add_patch(plt.Rectangle((4, y), 0.95, 0.9, color="tab:orange" if r.get("guards") else "0.85"))
        ax.text(5.1, y + 0.45, f"{r['error']}   {('guards: ' + r['guards']) if r.get('guards') else ''}",
                va="center", fontsize=7)
        ax.text(-0.1, y + 0.45, f"{r['scenario']}: {r['variant']}", va="center", ha="right", fontsize=7)
    ax.set_xlim(-9.5, 24)
    ax.set_ylim(0, len(results))
    ax.set_xticks([j + 0.47 for j in range(len(cols))])
    ax.set_xticklabels(cols, fontsize=7, rotation=30)
    ax.set_yticks([])
    for s in ax.spines.values():
        s.set_visible(False)
    ax.set_title("Stress suite: green = passed, red = failed, grey = stopped before it could be judged, "
                 "orange = a run-time guard warned; error against the analytical solution", fontsize=9)
    fig.tight_layout()
    plotting.save(fig, PNG, dpi=120)


if __name__ == "__main__":
    main()
