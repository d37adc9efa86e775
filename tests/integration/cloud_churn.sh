#!/usr/bin/env bash
# Grains inserted (rained in above the cloud) and deleted (crossing a plane below it)
# during the coupled run, on 1, 2 and 4 ranks, while the cloud crosses the sub-domain
# boundaries: at every coupling step the exchange counts each grain once, so the number
# of grains it finds in the fluid equals LIGGGHTS' own count (the mesh covers the DEM box),
# and the volume it maps to the cells equals that of those grains (to 1e-9; the exchange
# itself stops the run on a mismatch). Insertion depends on LIGGGHTS' decomposition, so
# runs on different rank counts are different piles of grains: each is checked on its own.
# In parallel, each rank's traffic at every coupling step (processorN/exchange_0.csv) stays
# within what the protocol allows for the particles it sent and received (their records,
# shares, scales and fluid states: CouplingMap's StepTraffic), at most one message per
# neighbour and round, and the neighbours are other ranks: the traffic follows the
# particles at the cuts, whatever the churn.
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
for np in 1 2 4; do
  "$root/cases/cloud/Allrun" --smoke --churn -np "$np" --out "$out/np$np" | grep -E '^cloud'
  /usr/bin/python3 - "$out/np$np" <<'PY'
import csv, glob, json, math, sys
d = sys.argv[1]
par = json.load(open(d + "/parameters.json"))
rows = [r for f in sorted(glob.glob(d + "/run/CFD/coupling_*.csv")) for r in csv.DictReader(open(f))]
assert len(rows) >= 190, len(rows)
vp = math.pi / 6 * par["d"] ** 3
bad = [r for r in rows if int(r["dem_particles"]) != int(r["particles_in_fluid"])
       or abs(float(r["particle_volume_in_cells"]) - vp * int(r["dem_particles"])) > 1e-9 * vp * int(r["dem_particles"])]
counts = [int(r["dem_particles"]) for r in rows]
print(f"{d}: {len(rows)} coupling steps, grains {counts[0]} -> {max(counts)} -> {counts[-1]}; "
      f"steps where the exchange's count or volume differs from LIGGGHTS': {len(bad)}")
if bad:
    sys.exit(f"FAIL: first mismatch {bad[0]}")
if not (max(counts) > counts[0] and counts[-1] < max(counts)):
    sys.exit("FAIL: the run did not both insert and delete grains")
ranks = sorted(glob.glob(d + "/run/CFD/processor*/exchange_0.csv"))
if par["ranks"] > 1 and len(ranks) != par["ranks"]:
    sys.exit(f"FAIL: {len(ranks)} exchange_0.csv files for {par['ranks']} ranks")
ROUNDS = 4
for f in ranks:
    steps = list(csv.DictReader(open(f)))
    assert len(steps) == len(rows), (f, len(steps), len(rows))
    n = lambda s, k: int(s[k])
    over = [s for s in steps if n(s, "doubles") > n(s, "doubles_bound")
            or n(s, "messages") > ROUNDS * n(s, "neighbours") or n(s, "neighbours") > par["ranks"] - 1]
    kb = [8e-3 * n(s, "doubles") for s in steps]
    print(f"  {f.split('/')[-2]}: neighbours {max(n(s, 'neighbours') for s in steps)}, "
          f"kB per step {sum(kb) / len(kb):.1f} mean / {max(kb):.1f} most, particles sent per step "
          f"{max(n(s, 'particles_sent') for s in steps)} most (own {max(n(s, 'particles_own') for s in steps)} most); "
          f"steps beyond the protocol's bound: {len(over)}")
    if over:
        sys.exit(f"FAIL: {f}: {over[0]}")
PY
done
