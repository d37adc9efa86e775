# Helpers shared by the bench scripts (source it after tools/case-functions.sh).

# dem_only COUPLED_RUN OUT END NP: the coupled cloud run's LIGGGHTS script without the fix
# couple/soil (integrated with LIGGGHTS' nve/sphere), run standalone for the DEM steps of
# END simulated seconds on NP ranks, with the variables exactly as soilFoam handed them
# (read from couplingProperties itself, not through foamDictionary, which prints six
# digits: s 0.0005 instead of 0.00049999961 turns the overlapping lattice into one exactly
# touching, without contact forces: a DEM-only run a fifth cheaper than the scene it
# stands for). Its log: OUT/log.liggghts.
dem_only() {
  local run=$1 dest=$2 end=$3 np=$4
  local dem="$run/run/DEM" script="$run/run/DEM/in.demonly"
  sed -e '/couple\/soil/d' "$dem/in.cloud" > "$script"
  local steps
  steps=$($PYTHON - "$run/parameters.json" "$end" <<'PY'
import json, sys
print(round(float(sys.argv[2]) / json.load(open(sys.argv[1]))["dt_dem"]))
PY
)
  echo "run $steps" >> "$script"
  local vars
  mapfile -t vars < <($PYTHON - "$run/run/CFD/constant/couplingProperties" "$run" "$dest" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
body = re.search(r"demVariables\s*\{([^}]*)\}", text).group(1)
for k, v in re.findall(r"(\w+)\s+([^;]+);", body):
    v = v.strip().strip('"').replace(sys.argv[2], sys.argv[3])
    if k == "integrator":  # LIGGGHTS alone integrates with its own, without the drag
        v = "nve/sphere"
    print("-var", k, v, sep="\n")
PY
)
  mkdir -p "$dest"
  local launch=(mpi_local)
  [ "$np" -gt 1 ] && launch=(mpi_run "$np")
  (cd "$dem" && "${launch[@]}" liggghts -in "$script" -log "$dest/log.liggghts" "${vars[@]}" \
     -var restarted 0 -var restart_file none > "$dest/stdout.log" 2>&1) \
    || { tail "$dest/stdout.log"; die "DEM-only run failed; log: $dest/log.liggghts"; }
}

# end_and_repeat_options ARGS...: the cloud benches' options, --end T (simulated
# time per run, default 0.02 s = 40 couplings) and --repeat R (runs of each kind, default
# 3; the fastest counts), into $end and $repeat; -h prints the calling script's usage.
end_and_repeat_options() {
  end=0.02; repeat=3
  while [ $# -gt 0 ]; do
    case "$1" in
      --end) opt_number end '> 0' 'simulated time per run in s' "$@"; shift ;;
      --repeat) opt_int repeat '>= 1' 'runs of each kind' "$@"; shift ;;
      -h|--help) print_usage "$0"; exit 0 ;;
      *) unknown_option "$1" "--end T, --repeat R" ;;
    esac
    shift
  done
}
