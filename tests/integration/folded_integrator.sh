#!/usr/bin/env bash
# nve/sphere/soil folds couple/soil's drag into nve/sphere's second half-kick. Where the
# drag is the last force added (fix gravity and the wall before couple/soil, no force fix
# after it), it does the same operations in the same order as nve/sphere with the drag in
# a pass of its own, so the grain's path must be the same to the last digit written
# (tolerance 0: any difference is a changed operation). The settling grain starts just
# above the floor and is launched sideways, so that it slides, rolls and spins on the floor
# (friction: the torque's half-kick is compared too).
# Each variant integrates it another way:
#   reference      nve/sphere on all, couple/soil's drag in post_force
#   folded_all     nve/sphere/soil on group all (post_force adds no drag)
#   folded_group   nve/sphere/soil on a group that holds the grain (the drag by group)
#   folded_empty   nve/sphere on all, nve/sphere/soil on a group without grains (post_force
#                  adds the drag of the grains outside it)
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tools/case-functions.sh"
ensure_built
script=../DEM/in.settling
nve='^fix integr all nve\/sphere$'
declare -A edits=(
  [reference]=""
  [folded_all]="sed -i 's/$nve/fix integr all nve\/sphere\/soil/' $script"
  [folded_group]="sed -i 's/$nve/group grain id 1\nfix integr grain nve\/sphere\/soil/' $script"
  [folded_empty]="sed -i 's/$nve/&\ngroup nobody id 2\nfix integr2 nobody nve\/sphere\/soil/' $script"
)
for name in reference folded_all folded_group folded_empty; do
  run="$out/$name"
  fresh_run_dir "$root/cases/settling" "$run"
  mkdir -p "$run/results"
  (
    cd "$run/CFD"
    sed -i 's/^endTime .*/endTime 0.2;/' system/controlDict
    # a sideways launch 0.1 mm above the floor, and the spin and sideways velocity written
    # every 10 steps
    sed -i -e 's/^velocity        all set 0.0 0.0 0.0/velocity        all set 0.05 0.0 0.0/' \
           -e 's/^create_atoms    1 single ${x0} ${x0} ${z0} units box/create_atoms    1 single ${x0} ${x0} 0.0006 units box/' \
           -e 's/^fix traj .*/&\nvariable wy equal omegay[1]\nvariable vx equal vx[1]\nfix spin all print 10 "${t},${vx},${wy}" file ${results}\/spin.csv screen no title "t,vx,wy"/' $script
    grep -q 'velocity        all set 0.05' $script && grep -q 'spin.csv' $script && grep -q ' 0.0006 units' $script
    if [ -n "${edits[$name]}" ]; then eval "${edits[$name]}"; grep -q 'nve/sphere/soil' $script; fi
    blockMesh > log.blockMesh 2>&1
    "$SOILFOAM" > log.soilFoam 2>&1 || { tail -5 log.soilFoam; die "$name: soilFoam failed (log: $run/CFD/log.soilFoam)"; }
  )
done
$PYTHON - "$out" <<'PY'
import csv, sys
out = sys.argv[1]
def rows(name, f):
    return list(csv.reader(open(f"{out}/{name}/results/{f}")))
ref_t, ref_s = rows("reference", "trajectory.csv"), rows("reference", "spin.csv")
spin = max(abs(float(r[2])) for r in ref_s[1:])
slide = abs(float(ref_s[-1][1]))
# the scene must test what it claims: the grain reached the floor, spun and slowed
assert len(ref_t) > 1000 and min(float(r[1]) for r in ref_t[1:]) < 0.5e-3, "the grain did not touch the floor"
assert spin > 1.0, f"the grain hardly spun (|omega_y| at most {spin:g} rad/s)"
bad = 0
for name in ("folded_all", "folded_group", "folded_empty"):
    same = rows(name, "trajectory.csv") == ref_t and rows(name, "spin.csv") == ref_s
    print(f"{name}: trajectory ({len(ref_t) - 1} rows) and spin ({len(ref_s) - 1} rows) "
          f"{'identical to' if same else 'DIFFER from'} nve/sphere's")
    bad += not same
print(f"largest spin {spin:.3g} rad/s; sideways velocity at the end {slide:.3g} m/s (launched at 0.05)")
sys.exit(1 if bad else 0)
PY
