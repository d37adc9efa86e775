#!/usr/bin/env bash
# nve/sphere/soil folds couple/soil's drag into nve/sphere's second half-kick. Where the
# drag is the last force added (fix gravity and the wall before couple/soil, no force fix
# after it), it does the same operations in the same order as nve/sphere with the drag in
# a pass of its own, so the grains' paths must be the same to the last digit written
# (tolerance 0: any difference is a changed operation). The settling case gets two grains
# just above the floor, launched sideways, so that they slide, roll and spin on the floor
# (friction: the torque's half-kick is compared too). Each variant integrates them another
# way:
#   reference      nve/sphere on all, couple/soil's drag in post_force
#   folded_all     nve/sphere/soil on group all (post_force adds no drag)
#   folded_group   nve/sphere/soil on grain 1, nve/sphere on grain 2 (the drag of one in
#                  the fold, of the other in post_force, in the same run)
#   folded_empty   nve/sphere on all, nve/sphere/soil on a group without grains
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
  [folded_group]="sed -i 's/$nve/group one id 1\ngroup two id 2\nfix integr one nve\/sphere\/soil\nfix integr2 two nve\/sphere/' $script"
  [folded_empty]="sed -i 's/$nve/&\ngroup nobody id 3\nfix integr2 nobody nve\/sphere\/soil/' $script"
)
for name in reference folded_all folded_group folded_empty; do
  run="$out/$name"
  fresh_run_dir "$root/cases/settling" "$run"
  mkdir -p "$run/results"
  (
    cd "$run/CFD"
    sed -i 's/^endTime .*/endTime 0.2;/' system/controlDict
    # two grains 0.1 mm above the floor, 5 mm apart, launched sideways; their spin and
    # sideways velocity written every 10 steps
    sed -i -e 's/^velocity        all set 0.0 0.0 0.0/velocity        all set 0.05 0.0 0.0/' \
           -e 's/^create_atoms    1 single ${x0} ${x0} ${z0} units box/create_atoms    1 single ${x0} ${x0} 0.0006 units box\ncreate_atoms    1 single $(v_x0+0.005) ${x0} 0.0006 units box\nset             atom 2 diameter ${d} density ${rho_p}/' \
           -e 's/^fix traj .*/&\nvariable wy1 equal omegay[1]\nvariable vx1 equal vx[1]\nvariable wy2 equal omegay[2]\nvariable vx2 equal vx[2]\nvariable z2 equal z[2]\nfix spin all print 10 "${t},${vx1},${wy1},${vx2},${wy2},${z2}" file ${results}\/spin.csv screen no title "t,vx1,wy1,vx2,wy2,z2"/' $script
    grep -q 'velocity        all set 0.05' $script && grep -q 'spin.csv' $script && grep -q 'atom 2 diameter' $script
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
spin = min(max(abs(float(r[k])) for r in ref_s[1:]) for k in (2, 4))  # the lesser grain's
slide = abs(float(ref_s[-1][1]))
# the scene must test what it claims: the grain reached the floor, spun and slowed
assert len(ref_t) > 1000 and min(float(r[1]) for r in ref_t[1:]) < 0.5e-3, "the grain did not touch the floor"
assert spin > 1.0, f"a grain hardly spun (|omega_y| at most {spin:g} rad/s)"
assert abs(float(ref_s[-1][5]) - float(ref_t[-1][1])) < 1e-4, "the two grains are not side by side on the floor"
bad = 0
for name in ("folded_all", "folded_group", "folded_empty"):
    same = rows(name, "trajectory.csv") == ref_t and rows(name, "spin.csv") == ref_s
    print(f"{name}: trajectory ({len(ref_t) - 1} rows) and spin ({len(ref_s) - 1} rows) "
          f"{'identical to' if same else 'DIFFER from'} nve/sphere's")
    bad += not same
print(f"spin up to {spin:.3g} rad/s (the lesser grain's); grain 1's sideways velocity at the end {slide:.3g} m/s (launched at 0.05)")
sys.exit(1 if bad else 0)
PY
