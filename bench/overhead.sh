#!/usr/bin/env bash
# Coupling overhead (issue 6): the cloud of 20736 grains (--nxy 36), 100 DEM steps per
# CFD step, one rank: the cloud at n = 0.9 (no contacts, falling), and the same lattice
# with the grains touching (n = 0.4764, six contacts each) resting on the bottom (the same
# mechanics with and without the fluid: a packing at rest). The coupled run against
#   DEM only: the same LIGGGHTS script and steps, standalone, without the fix couple/soil;
#   CFD only: the fluid-solve phase of the coupled run's own breakdown (the same mesh,
#             porosity and sources; the solve does not know where they came from).
# overhead = coupled total / (DEM only + CFD only) - 1: the fix's per-step drag, locate,
# void fraction, forces, exchange, the rates and everything between the two codes.
# The coupled runs are made with each integrator: nve/sphere/soil (the drag folded into
# the half-kick, the case's default) and LIGGGHTS' nve/sphere (the drag in a pass of its own).
# This machine's speed drifts by up to 2x over minutes (a shared virtual machine), so the
# coupled and the DEM-only runs alternate, each R times, and the fastest of each counts.
#   bench/overhead.sh [--end T] [--repeat R]   (defaults 0.02 s = 40 CFD steps, R = 3)
#   -> bench/results/overhead.csv (one row per porosity and integrator), bench/results/overhead.png
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/case-functions.sh"
source "$here/bench-functions.sh"
end_and_repeat_options "$@"
csvfile=$here/results/overhead.csv
partial=$csvfile.partial   # the table so far: it replaces the last one only when complete
rm -f "$partial"
for scene in "0.9 23" "0.4764 0"; do
read -r n k0 <<< "$scene"
out=$here/results/overhead/n$n
rm -rf "$out"; mkdir -p "$out"
integrators="nve/sphere/soil nve/sphere"
for ((rep = 1; rep <= repeat; rep++)); do
  run=$out/rep$rep
  mkdir -p "$run"
  for integrator in $integrators; do
    coupled=$run/coupled_${integrator//\//_}
    "$root/cases/cloud/Allrun" --nxy 36 --n "$n" --k0 "$k0" --end "$end" --integrator "$integrator" \
      --out "$coupled" > "$coupled.log" 2>&1 || { tail "$coupled.log"; die "coupled run failed"; }
  done
  dem_only "$coupled" "$run/demonly" "$end" 1
done
for integrator in $integrators; do
$PYTHON - "$out" "$repeat" "$partial" "$n" "$integrator" <<'PY'
import os, re, sys
out, repeat, csv, n, integrator = sys.argv[1], int(sys.argv[2]), sys.argv[3], float(sys.argv[4]), sys.argv[5]
runs = []
for rep in range(1, repeat + 1):
    text = open(f"{out}/rep{rep}/coupled_{integrator.replace('/', '_')}/run/CFD/log.soilFoam").read()
    ph = lambda name: float(re.search(r"^\s*" + re.escape(name) + r"\s+([0-9.]+) s", text, re.M).group(1))
    loop = float(re.findall(r"Loop time of ([0-9.e+-]+)", open(f"{out}/rep{rep}/demonly/log.liggghts").read())[-1])
    runs.append(dict(total=ph("total"), dem=ph("DEM (LIGGGHTS)"), cfd=ph("CFD (fluid solve)"),
                     coupling=sum(ph(k) for k in ("locate", "void fraction", "forces", "exchange")),
                     loop=loop, steps=int(re.search(r"Coupled (\d+) CFD steps", text).group(1)),
                     grains=int(re.search(r"particles (\d+)", text).group(1)),
                     share=float(re.search(r"drag law evaluated at ([0-9.]+) %", text).group(1)),
                     fix=float(re.search(r"drag at every step ([0-9.]+) s", text).group(1)),
                     ns=float(re.search(r"\(([0-9.]+) ns per grain-step", text).group(1)),
                     inside=float(re.search(r"([-+0-9.]+) % on the rest of the run", text).group(1))))
best = min(runs, key=lambda r: r["total"])        # the fastest coupled run
loop = min(r["loop"] for r in runs)               # the fastest DEM-only run
spread = lambda xs: round(max(xs) / min(xs) - 1, 3)
overhead = best["total"] / (loop + best["cfd"]) - 1
row = dict(grains=best["grains"], porosity=n, integrator=integrator, cfd_steps=best["steps"], repeats=repeat,
           coupled_total_s=best["total"], coupled_dem_s=best["dem"], cfd_s=best["cfd"],
           coupling_phases_s=round(best["coupling"], 4), dem_only_loop_s=round(loop, 3),
           fix_drag_s=best["fix"], fix_ns_per_grain_step=best["ns"], drag_law_share_pct=best["share"],
           overhead_inside_run_pct=best["inside"],
           coupled_spread=spread([r["total"] for r in runs]), dem_only_spread=spread([r["loop"] for r in runs]),
           overhead=round(overhead, 4))
new = not os.path.exists(csv)
with open(csv, "a") as f:
    if new:
        f.write(",".join(row) + "\n")
    f.write(",".join(str(v) for v in row.values()) + "\n")
for k, v in row.items():
    print(f"{k:22s} {v}")
print(f"overhead, {integrator}: coupled {best['total']:.2f} s against DEM only {loop:.2f} s + CFD only {best['cfd']:.2f} s: "
      f"{100 * overhead:+.1f} % (fastest of {repeat} each); inside the run {best['inside']:+.1f} %")
PY
done
done
mv "$partial" "$csvfile"
$PYTHON "$here/overhead_plot.py" "$csvfile" "$here/results/overhead.png"
