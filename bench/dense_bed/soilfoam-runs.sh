# The dense bed's soilFoam runs, set up one way for bench/dense_bed.sh and
# bench/dense_bed/overhang.sh (source it after tools/case-functions.sh).
dense_bed_scene=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

# dense_bed_steps END: sets dt, DPMFoam's collision sub-step over its first 0.03 s (3
# move-collide subCycles), and write, the interval at which both codes write (and the
# analysis samples): 0.01 s, or END if shorter.
dense_bed_steps() {
  dt=$(calc '2e-5 / 3')
  write=$(calc 'min(0.01, end)' end="$1")
}

# prepare_soilfoam DIR END EVERY DT WRITE: DIR made anew from bench/dense_bed/soilfoam with
# the lattice, END, the CFD step EVERY x DT and the writes every WRITE.
prepare_soilfoam() {
  local dir=$1 end=$2 n=$3 dt=$4 write=$5
  fresh_run_dir "$dense_bed_scene/soilfoam" "$dir"
  $PYTHON "$dense_bed_scene/make_scene.py" data "$dir/DEM/scene.data"
  set_entry "$dir/CFD/system/controlDict" endTime "$end"
  set_entry "$dir/CFD/system/controlDict" writeInterval "$write"
  set_entry "$dir/CFD/system/controlDict" deltaT "$(calc 'n * dt' n="$n" dt="$dt")"
  set_entry "$dir/CFD/constant/couplingProperties" demVariables \
    "{ dt $dt; every $n; data \"$dir/DEM/scene.data\"; results \"$dir\"; dump_every $(calc 'round(w / dt)' w="$write" dt="$dt"); }"
}

# run_prepared DIR: soilFoam on DIR; its wall time into DIR/done (the mark a resumed bench
# skips it by).
run_prepared() {
  local dir=$1 start; start=$(date +%s.%N)
  run_solver "$dir" 1 > "$dir/run.out" 2>&1 || { tail -20 "$dir/run.out"; die "soilFoam failed in $dir; log: $dir/CFD/log.soilFoam"; }
  elapsed "$start" > "$dir/done"
}
