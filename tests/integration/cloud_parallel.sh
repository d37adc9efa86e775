#!/usr/bin/env bash
# The cloud of 5184 grains on 1, 2 and 4 ranks (4 oversubscribed on this machine): each
# within 1 % of the hindered settling velocity, and 2 and 4 ranks the same as 1 grain by
# grain; then LIGGGHTS' own integrator against the case's nve/sphere/soil, and a
# checkerboard decomposition against serial. Tolerance: the exchange must not change the physics; what is left is the linear
# solvers' (PCG iterates depend on the decomposition, p tolerance 1e-9): 1e-6 of v_h in
# velocity (5e-8 m/s) and that over the run's 0.1 s in position (5e-9 m = 1e-5 d).
# Measured: interior mean 8e-10 m/s; single grains 1e-8 m/s and 6e-10 m.
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
for np in 1 2 4; do
  "$root/cases/cloud/Allrun" --smoke -np "$np" --out "$out/np$np" --check 0.01
done
for np in 2 4; do
  /usr/bin/python3 "$root/tests/integration/compare_runs.py" "$out/np1" "$out/np$np" 5e-8 5e-9
done

# The case integrates with nve/sphere/soil (the drag folded into the half-kick). LIGGGHTS'
# nve/sphere with couple/soil's drag in a pass of its own does the same operations in the
# same order here (fix gravity comes before couple/soil, no force fix after it): the same
# grains and series as written, tolerance 0.
"$root/cases/cloud/Allrun" --smoke --integrator nve/sphere --out "$out/np1-nve-sphere" | grep -E '^cloud: interior'
/usr/bin/python3 "$root/tests/integration/compare_runs.py" "$out/np1" "$out/np1-nve-sphere" 0 0

# Any decomposition: cells dealt to 2 ranks like a checkerboard (decomposePar manual; no
# piece is a box, every face a processor face, so the general locator and the divided
# void fraction run), against serial, 0.03 s.
"$root/cases/cloud/Allrun" --smoke --end 0.03 --void-fraction divided --out "$out/divided-np1" | grep -E '^cloud: interior'
"$root/cases/cloud/Allrun" --smoke --end 0.03 --void-fraction divided -np 2 --method checkerboard \
  --out "$out/divided-checkerboard" | grep -E '^cloud: interior'
MIN_COMMON_TIMES=30 /usr/bin/python3 "$root/tests/integration/compare_runs.py" "$out/divided-np1" "$out/divided-checkerboard" 5e-8 5e-9
