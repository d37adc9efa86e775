#!/usr/bin/env bash
# "A dry scene starts no OpenFOAM" (issue 6), measured: the smoke sandpile (400 grains,
# hopper flow, 1 s) dry as the sandpile case runs it, standalone LIGGGHTS, against the
# same pile run through soilFoam in air (variant dry-air: the mesh, the fluid solve, the
# exchange and the fix's drag at every step, with rho 1.2 kg/m^3 and nu 1.5e-5 m^2/s).
# Time saved by skipping, and what the skipped air would have changed in the pile.
# Runs alternate, R times each (this machine's speed drifts); the fastest of each counts.
# A 400-grain pile is small: two more dry piles from other insertion seeds show how much
# its height, angle and dip move from one pile of the same kind to the next.
#   bench/dry_scene.sh [--repeat R]   (default 2)  -> bench/results/dry_scene.csv
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/case-functions.sh"
repeat=2
while [ $# -gt 0 ]; do
  case "$1" in
    --repeat) opt_int repeat '>= 1' 'runs of each variant' "$@"; shift ;;
    *) unknown_option "$1" "--repeat R" ;;
  esac
  shift
done
out=$here/results/dry_scene
rm -rf "$out"; mkdir -p "$out"
for ((rep = 1; rep <= repeat; rep++)); do
  for v in dry dry-air; do
    "$root/cases/sandpile/Allrun" --smoke --variant "$v" --out "$out/rep$rep" > "$out/rep$rep.$v.log" 2>&1 \
      || { tail "$out/rep$rep.$v.log"; die "sandpile $v failed"; }
  done
done
seeds=(1299709 7368787)   # primes other than the script's particletemplate seed (15485863)
for p in "${seeds[@]}"; do
  "$root/cases/sandpile/Allrun" --smoke --variant dry --seed "$p" --out "$out/seed_$p" > "$out/seed_$p.log" 2>&1 \
    || { tail "$out/seed_$p.log"; die "sandpile dry (seed $p) failed"; }
done
$PYTHON - "$out" "$repeat" "$here/results/dry_scene.csv" "${seeds[@]}" <<'PY'
import json, sys
out, repeat, csv, seeds = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4:]
keys = ["pile_height", "angle_of_repose_deg", "dip_ratio", "base_force_over_weight"]
rows = {}
for v in ("dry", "dry-air"):
    runs = [json.load(open(f"{out}/rep{r}/{v}/summary.json")) for r in range(1, repeat + 1)]
    best = dict(runs[0])
    best["wall_seconds"] = min(r["wall_seconds"] for r in runs)
    best["wall_spread"] = round(max(r["wall_seconds"] for r in runs) / best["wall_seconds"] - 1, 3)
    rows[v] = best
others = [json.load(open(f"{out}/seed_{p}/dry/summary.json")) for p in seeds]
for p, r in zip(seeds, others):
    rows[f"dry-seed{p}"] = r
with open(csv, "w") as f:
    f.write("variant,wall_s,wall_spread," + ",".join(keys) + "\n")
    for v, r in rows.items():
        f.write(f"{v},{r['wall_seconds']},{r.get('wall_spread', '')}," + ",".join(f"{r[k]:.6g}" for k in keys) + "\n")
d, a = rows["dry"], rows["dry-air"]
print(f"dry scene: standalone LIGGGHTS {d['wall_seconds']:.1f} s, through soilFoam in air {a['wall_seconds']:.1f} s: "
      f"skipping OpenFOAM saves {a['wall_seconds'] - d['wall_seconds']:.1f} s "
      f"({100 * (1 - d['wall_seconds'] / a['wall_seconds']):.0f} % of the coupled run)")
for k in keys:
    piles = [d[k]] + [r[k] for r in others]
    print(f"  {k:24s} dry {d[k]:.5g}   in air {a[k]:.5g}   ({100 * (a[k] / d[k] - 1):+.1f} %);"
          f"   dry piles of {len(piles)} seeds from {min(piles):.5g} to {max(piles):.5g}")
PY
