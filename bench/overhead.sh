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
#   bench/overhead.sh [--end T]   (default 0.02 s = 40 CFD steps, 4000 DEM steps)
#   -> bench/results/overhead.csv (one row per porosity)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/case-functions.sh"
end=0.02
[ "${1:-}" = --end ] && end=${2:?}
csvfile=$here/results/overhead.csv
rm -f "$csvfile"
for scene in "0.9 23" "0.4764 0"; do
read -r n k0 <<< "$scene"
out=$here/results/overhead/n$n
rm -rf "$out"; mkdir -p "$out"
"$root/cases/cloud/Allrun" --nxy 36 --n "$n" --k0 "$k0" --end "$end" --out "$out/coupled" > "$out/coupled.log" 2>&1 \
  || { tail "$out/coupled.log"; die "coupled run failed"; }
cfd="$out/coupled/run/CFD"
# the same script without the fix, run standalone for the same number of DEM steps
script="$out/coupled/run/DEM/in.demonly"
sed -e '/couple\/soil/d' "$out/coupled/run/DEM/in.cloud" > "$script"
steps=$($PYTHON -c "import json; p = json.load(open('$out/coupled/parameters.json')); print(round($end / p['dt_dem']))")
echo "run $steps" >> "$script"
vars=$(foamDictionary -entry demVariables "$cfd/constant/couplingProperties" | $PYTHON -c "
import re, sys
body = sys.stdin.read()
body = body[body.index('{') + 1:body.rindex('}')]
print(' '.join('-var %s %s' % (k, v.strip().strip('\"')) for k, v in re.findall(r'(\w+)\s+([^;]+);', body)))")
mkdir -p "$out/demonly"
vars=${vars//$out\/coupled/$out\/demonly}
start=$(date +%s.%N)
(cd "$out/coupled/run/DEM" && liggghts -in "$script" -log "$out/demonly/log.liggghts" $vars -var restarted 0 -var restart_file none > "$out/demonly.log" 2>&1) \
  || { tail "$out/demonly.log"; die "DEM-only run failed"; }
dem_only=$($PYTHON -c "import time; print(round(time.time() - $start, 3))")
$PYTHON - "$cfd/log.soilFoam" "$out/demonly/log.liggghts" "$dem_only" "$csvfile" "$n" <<'PY'
import os, re, sys
log, demlog, dem_wall, csv, n = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4], float(sys.argv[5])
text = open(log).read()
ph = lambda name: float(re.search(r"^\s*" + re.escape(name) + r"\s+([0-9.]+) s", text, re.M).group(1))
total, dem, cfd = ph("total"), ph("DEM (LIGGGHTS)"), ph("CFD (fluid solve)")
coupling = sum(ph(n) for n in ("locate", "void fraction", "forces", "exchange"))
loop = float(re.findall(r"Loop time of ([0-9.e+-]+)", open(demlog).read())[-1])
steps = int(re.search(r"Coupled (\d+) CFD steps", text).group(1))
grains = int(re.search(r"particles (\d+)", text).group(1))
overhead = total / (loop + cfd) - 1
row = dict(grains=grains, porosity=n, cfd_steps=steps, coupled_total_s=total, coupled_dem_s=dem, cfd_s=cfd,
           coupling_phases_s=round(coupling, 4), dem_only_loop_s=loop, dem_only_wall_s=dem_wall,
           fix_drag_in_dem_s=round(dem - loop, 4), overhead=round(overhead, 4))
new = not os.path.exists(csv)
with open(csv, "a") as f:
    if new:
        f.write(",".join(row) + "\n")
    f.write(",".join(str(v) for v in row.values()) + "\n")
for k, v in row.items():
    print(f"{k:22s} {v}")
print(f"overhead: coupled {total:.2f} s against DEM only {loop:.2f} s + CFD only {cfd:.2f} s: {100 * overhead:+.1f} %")
PY
done
