#!/usr/bin/env bash
# Grains thrown through still water in a fully periodic box (periodic_box/). LIGGGHTS keeps a
# grain that crossed a periodic face outside its box until it next re-neighbours. Asserted:
#   - every grain is coupled at every coupling step (coupling log: dem_particles equal to
#     particles_in_fluid);
#   - the grains' momentum is the same, step by step, as in the run that re-neighbours at
#     every DEM step (no grain ever outside the box), to 1e-9 of its initial value: the
#     physics does not depend on LIGGGHTS' neighbour schedule.
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tools/case-functions.sh"

# run_box NAME DEM_VARIABLES
run_box() {
  local run="$out/$1"
  rm -rf "$run"; mkdir -p "$run/results"
  cp -r "$root/tests/integration/periodic_box/CFD" "$root/tests/integration/periodic_box/DEM" "$run/"
  set_entry "$run/CFD/constant/couplingProperties" demVariables "$2"
  ( cd "$run/CFD" && blockMesh > log.blockMesh 2>&1 && timeout 300 "$SOILFOAM" > log.soilFoam 2>&1 ) \
    || { tail -20 "$run/CFD/log.soilFoam"; echo "FAIL $1: soilFoam failed"; exit 1; }
}
run_box wide-skin "{ skin 0.003; check yes; }"
run_box every-step "{ skin 0.0001; check no; }"

"$PYTHON" - "$out/wide-skin" "$out/every-step" <<'PY'
import csv, sys
from pathlib import Path
ok = True
for run in sys.argv[1:]:
    rows = list(csv.DictReader(open(Path(run) / "CFD" / "coupling_0.csv")))
    missed = [(r["t"], int(r["dem_particles"]) - int(r["particles_in_fluid"])) for r in rows
              if r["dem_particles"] != r["particles_in_fluid"]]
    print(f"{Path(run).name}: {len(rows)} coupling steps, {len(missed)} with grains not coupled {missed[:5]}")
    ok = ok and not missed and len(rows) == 150
load = lambda run: [list(map(float, l.split())) for l in (Path(run) / "results" / "grain_momentum.txt").read_text().splitlines()
                    if l and not l.startswith("#")]
a, b = load(sys.argv[1]), load(sys.argv[2])
scale = max(abs(x) for x in a[0])
dev = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb)) / scale
print(f"grain momentum, wide skin against re-neighbouring every step: {len(a)} samples, max deviation {dev:.2e} of the initial")
ok = ok and len(a) == len(b) and len(a) > 100 and dev <= 1e-9
sys.exit(0 if ok else 1)
PY
