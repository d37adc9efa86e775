#!/usr/bin/env bash
# A dense scene side by side with OpenFOAM's own DPMFoam (issue 17, part 1): OpenFOAM's
# Goldschmidt tutorial (tutorials/lagrangian/DPMFoam/Goldschmidt of v1912, rebuilt in
# bench/dense_bed/): 24750 glass beads of 2.5 mm (rho 2526) released from a 3 mm lattice in
# a column of 15 x 150 x 450 mm (2 x 30 x 90 cells) with air entering the bottom at a
# superficial 1.875 m/s (Ergun / Wen-Yu drag; Hertzian spring-slider-dashpot contacts).
#   DPMFoam:  bench/dense_bed/dpmfoam, the tutorial's settings (CFD step 2e-5 s, collisions
#             sub-cycled inside it, 2 to 6 sub-steps as the beads speed up)
#   soilFoam: bench/dense_bed/soilfoam, one grain per parcel, the same beads, mesh, air,
#             drag law (gidaspow), contact law (DEM/materials.liggghts), DEM step (6.67e-6 s)
#             and end time; the CFD step every x the DEM step (default 30: 2e-4 s)
# The runs alternate soilFoam, DPMFoam, soilFoam, ... (this machine's speed drifts); then two
# soilFoam runs: one with DPMFoam's CFD step (every 3), to show what the longer CFD step
# changes, and one with DPMFoam's smallest collision sub-step as the DEM step (DPMFoam
# shortens its sub-step as the beads speed up: 2e-5 s / the most sub-cycles of its log),
# the CFD step kept at 2e-4 s.
# Each run's folder is kept with a 'done' mark; a stopped bench resumes, skipping the runs
# done. bench/dense_bed/compare.py compares wall time per simulated second (and where each
# spends it: soilFoam's own breakdown, DPMFoam's profiling), the pressure drop over the bed
# against the beads' buoyant weight per area, and the beads' mean height against time.
#   bench/dense_bed.sh [--end T] [--pairs K] [--every N] [--out DIR]
#     defaults: T = 0.3 s, K = 2, N = 30, DIR = bench/results/dense_bed
#   -> DIR/runs.csv, DIR/summary.json, bench/results/dense_bed.csv, bench/results/dense_bed.png
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/case-functions.sh"
end=0.3; pairs=2; every=30; out=$here/results/dense_bed
while [ $# -gt 0 ]; do
  case "$1" in
    --end) opt_number end '> 0 <= 5' 'simulated time per run in s (the tutorial runs 5 s)' "$@"; shift ;;
    --pairs) opt_int pairs '>= 1 <= 10' 'soilFoam / DPMFoam pairs' "$@"; shift ;;
    --every) opt_int every '>= 1 <= 1000' 'DEM steps per soilFoam CFD step' "$@"; shift ;;
    --out) opt_out out "$@"; shift ;;
    -h|--help) print_usage "$0"; exit 0 ;;
    *) unknown_option "$1" "--end T, --pairs K, --every N, --out DIR" ;;
  esac
  shift
done
scene=$here/dense_bed
source "$scene/soilfoam-runs.sh"
dense_bed_steps "$end"
ensure_built
mkdir -p "$out"
# The settings of a finished run; a run done with other settings is run again.
settings="end=$end every=$every"
[ -f "$out/settings" ] && [ "$(cat "$out/settings")" != "$settings" ] && {
  echo "dense_bed: $out holds runs with other settings ($(cat "$out/settings")); they are run again"
  rm -rf "$out"/soilfoam_* "$out"/dpmfoam_*; }
echo "$settings" > "$out/settings"

run_soilfoam() {  # NAME EVERY [DT]
  local dir=$out/$1 n=$2 dt=${3:-$dt}
  [ -f "$dir/done" ] && { echo "dense_bed: $1 done before; kept"; return; }
  prepare_soilfoam "$dir" "$end" "$n" "$dt" "$write"
  echo "dense_bed: $1: soilFoam, $end s, CFD step $n x $dt s"
  run_prepared "$dir"
}

run_dpmfoam() {  # NAME
  local dir=$out/$1
  [ -f "$dir/done" ] && { echo "dense_bed: $1 done before; kept"; return; }
  fresh_dir "$dir"
  cp -r "$scene/dpmfoam"/* "$dir/"
  $PYTHON "$scene/make_scene.py" positions "$dir/constant/kinematicCloudPositions"
  set_entry "$dir/system/controlDict" endTime "$end"
  set_entry "$dir/system/controlDict" writeInterval "$write"
  echo "dense_bed: $1: DPMFoam, $end s (about 9.5 h per simulated second here)"
  (cd "$dir" && blockMesh > log.blockMesh 2>&1) || die "blockMesh failed in $dir"
  local start; start=$(date +%s.%N)
  (cd "$dir" && DPMFoam > log.DPMFoam 2>&1) || { tail -20 "$dir/log.DPMFoam"; die "DPMFoam run $1 failed; log: $dir/log.DPMFoam"; }
  grep -q '^End' "$dir/log.DPMFoam" || die "DPMFoam run $1 did not finish; log: $dir/log.DPMFoam"
  echo "$(elapsed "$start")" > "$dir/done"
}

for ((k = 1; k <= pairs; k++)); do
  run_soilfoam "soilfoam_$k" "$every"
  run_dpmfoam "dpmfoam_$k"
done
run_soilfoam soilfoam_every3 3
most=$(grep -o '[0-9]* move-collide subCycles' "$out/dpmfoam_1/log.DPMFoam" | awk '$1 > m { m = $1 } END { print m + 0 }')
[ "$most" -ge 1 ] || die "no collision sub-cycles in $out/dpmfoam_1/log.DPMFoam"
fine=$(calc '2e-5 / m' m="$most")
run_soilfoam soilfoam_finest "$(calc 'round(2e-4 / f)' f="$fine")" "$fine"
$PYTHON "$scene/compare.py" "$out" --results "$here/results/dense_bed.csv"
