#!/usr/bin/env bash
# The dense bed's pressure drop with soilFoam's beads allowed to overhang the front and back
# as DPMFoam's do (docs/validation/dpmfoam.md): the LIGGGHTS walls at x = +-(7.5 + 1.0) mm,
# so that a bead's centre, not its surface, stops near the mesh's front and back (1 mm of
# its 1.25 mm radius out, so that beads pressed into the walls keep their centres in the
# mesh: at 1.25 mm out, 6 % of them had theirs outside by 0.2 s); the rest as
# bench/dense_bed.sh's soilFoam run. Twice: with the bench's void fraction (trilinear: the
# part of a bead outside the mesh is not in any cell) and with `centre` (a bead's whole
# volume in the cell of its centre, as DPMFoam counts it). Their pressure drops against time
# beside the bench's own soilFoam and DPMFoam runs (OUT of bench/dense_bed.sh).
#   bench/dense_bed/overhang.sh OUT    -> OUT/soilfoam_overhang_{trilinear,centre}/,
#                                         bench/results/dense_bed_overhang.csv
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
source "$root/tools/case-functions.sh"
source "$here/soilfoam-runs.sh"
[ $# -eq 1 ] || die "usage: bench/dense_bed/overhang.sh OUT (the folder of bench/dense_bed.sh's runs)"
out=$1
[ -f "$out/soilfoam_1/done" ] && [ -f "$out/dpmfoam_1/done" ] || die "$out: no finished soilfoam_1 and dpmfoam_1 (run bench/dense_bed.sh first)"
read -r end every < <(sed -e 's/end=//; s/every=//' "$out/settings")
dense_bed_steps "$end"
for vf in trilinear centre; do
dir=$out/soilfoam_overhang_$vf
if [ ! -f "$dir/done" ]; then
  prepare_soilfoam "$dir" "$end" "$every" "$dt" "$write"
  # the box a bead's radius wider, the front and back walls 1 mm further out
  sed -i -e 's/^-0.0075 0.0075 xlo xhi$/-0.009 0.009 xlo xhi/' "$dir/DEM/scene.data"
  grep -q '^-0.009 0.009 xlo xhi$' "$dir/DEM/scene.data" || die "make_scene.py's x bounds are not -0.0075 0.0075"
  sed -i -e 's/xplane -0.0075$/xplane -0.0085/; s/xplane 0.0075$/xplane 0.0085/' "$dir/DEM/in.bed"
  [ "$(grep -c 'xplane [-]*0.0085$' "$dir/DEM/in.bed")" = 2 ] || die "in.bed's x walls are not at -+0.0075"
  set_entry "$dir/CFD/constant/couplingProperties" voidFraction "$vf"
  echo "overhang: soilFoam with the front and back walls 1 mm out, void fraction $vf, $end s"
  run_prepared "$dir"
fi
done
$PYTHON - "$here" "$out" "$here/../results/dense_bed_overhang.csv" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import compare
out, csv_path = sys.argv[2], sys.argv[3]
runs = {"soilFoam (walls)": compare.soilfoam_run(f"{out}/soilfoam_1"),
        "soilFoam (overhang, trilinear)": compare.soilfoam_run(f"{out}/soilfoam_overhang_trilinear"),
        "soilFoam (overhang, centre)": compare.soilfoam_run(f"{out}/soilfoam_overhang_centre"),
        "DPMFoam": compare.dpmfoam_run(f"{out}/dpmfoam_1")}
times = [0.02, 0.05, 0.08, 0.10, 0.12, 0.15, 0.20]
def at(p, t):
    near = [v for s, v in p if abs(s - t) <= 2.5e-3]
    return sum(near) / len(near) / compare.WEIGHT_PER_AREA if near else float("nan")
with open(csv_path, "w") as f:
    f.write("run," + ",".join(f"dp_over_weight_t{t}" for t in times) + "\n")
    for name, r in runs.items():
        row = [at(r["p"], t) for t in times]
        f.write(name + "," + ",".join(f"{v:.4f}" for v in row) + "\n")
        print(f"{name:31s} " + "  ".join(f"{t:.2f}s {v:.2f}" for t, v in zip(times, row)))
print(f"overhang: {csv_path}")
PY
