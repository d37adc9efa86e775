#!/usr/bin/env bash
# Runs the settling case's smoke version and asserts the terminal velocity against the
# analytical one (Di Felice at n = 1).
#
# Tolerance 1 %: two effects of the method separate the model from the n = 1 solution at
# cells of 6 d: the centre-method porosity n = 1 - V_p/V_cell in the sphere's cell (-0.39 %
# on v_t, computed by compare.py), and the coarse cell's own fluid being dragged along
# (about +0.5 %: the cell's water gains (rho_p - rho_f)/rho * g * V_p/V_cell * h/v_t of speed
# while the sphere crosses it). Their sum is bounded by 1 %, the issue's target.
#
# With a reference folder (serial run) as 3rd argument, also asserts that the trajectory
# is the same as that run's to 0.1 % of v_t (1.4e-4 m/s): the exchange must not change the
# physics, and the only difference left is the linear solvers' (PCG iterates depend on the
# decomposition; the non-final pressure correctors stop at relTol 0.01).
set -euo pipefail
out=$1; np=$2; ref=${3:-}; shift 3 || shift $#   # further arguments go to Allrun
root=$(cd "$(dirname "$0")/../.." && pwd)
"$root/cases/settling/Allrun" --smoke -np "$np" --out "$out" --check 0.01 "$@"
if [ -n "$ref" ]; then
  /usr/bin/python3 - "$ref/trajectory.csv" "$out/trajectory.csv" "${SETTLING_TRAJECTORY_TOL:-1.4e-4}" <<'PY'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) and len(a) > 100, (len(a), len(b))
dv = max(abs(float(x["vz"]) - float(y["vz"])) for x, y in zip(a, b))
print(f"max |vz(np) - vz(serial)| = {dv:.3e} m/s over {len(a)} samples")
tol = float(sys.argv[3])
sys.exit(0 if dv <= tol else f"FAIL: parallel trajectory differs from serial by {dv} m/s")
PY
fi
