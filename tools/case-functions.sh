# Helpers shared by every case's Allrun (source it). Cases keep their physics in their own
# files; this only builds, copies the case to a work folder and starts the programs.

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$root/tools/foam-env.sh"
PYTHON=/usr/bin/python3     # Debian's, which has numpy and matplotlib
SOILFOAM="$root/build/bin/soilFoam"

die() { echo "ERROR: $*" >&2; exit 2; }

# Builds (and installs what is missing) unless SOILCFD_SKIP_BUILD=1.
ensure_built() {
  if [ "${SOILCFD_SKIP_BUILD:-0}" != 1 ] || [ ! -x "$SOILFOAM" ]; then
    bash "$root/tools/build.sh"
  fi
}

# fresh_run_dir CASE_DIR RUN_DIR: copies CFD/ and DEM/ of the case into RUN_DIR.
fresh_run_dir() {
  local case_dir=$1 run_dir=$2
  [ -d "$case_dir/CFD" ] || die "$case_dir: no CFD/ folder (an OpenFOAM case is needed)"
  [ -d "$case_dir/DEM" ] || die "$case_dir: no DEM/ folder (the LIGGGHTS script is needed)"
  rm -rf "$run_dir"
  mkdir -p "$run_dir"
  cp -r "$case_dir/CFD" "$case_dir/DEM" "$run_dir/"
}

# set_entry FILE KEY VALUE: sets a one-line top-level entry 'KEY value;' (foamDictionary
# would do it too, at a second of start-up per call).
set_entry() {
  local file=$1 key=$2 value=$3
  grep -qE "^[[:space:]]*$key[[:space:]]" "$file" || die "$file: no entry '$key' to set"
  case "$value" in "{"*) ;; *) value="$value;" ;; esac
  VALUE="$value" KEY="$key" perl -0pi -e 's/^(\s*)\Q$ENV{KEY}\E(\s+)(\{[^}]*\}|[^;\n]*;)/$1$ENV{KEY}$2$ENV{VALUE}/m' "$file"
}

# set_adaptive CFD_DIR SPEC: adaptive coupling in constant/couplingProperties, SPEC being
# MIN,MAX[,key=value...] (DEM steps per CFD step, then any adaptiveCoupling keyword, e.g.
# 10,1000,forceChange=0.05); an empty SPEC leaves the interval fixed.
set_adaptive() {
  local cfd=$1 spec=$2
  [ -n "$spec" ] || return 0
  local IFS=, parts entries
  read -r -a parts <<< "$spec"
  [ "${#parts[@]}" -ge 2 ] || die "--adaptive '$spec': expected MIN,MAX[,key=value...]"
  entries="minSteps ${parts[0]}; maxSteps ${parts[1]};"
  local kv
  for kv in "${parts[@]:2}"; do
    [[ "$kv" == *=* ]] || die "--adaptive '$spec': '$kv' is not key=value"
    entries="$entries ${kv%%=*} ${kv#*=};"
  done
  printf '\nadaptiveCoupling { %s }\n' "$entries" >> "$cfd/constant/couplingProperties"
}

# run_solver RUN_DIR NP [METHOD COEFFS]: blockMesh, (decomposePar with METHOD and its COEFFS,
# default simple "{ n (1 1 NP); }",) soilFoam; logs in RUN_DIR/CFD.
run_solver() {
  local run_dir=$1 np=${2:-1} method=${3:-simple} coeffs=${4:-"{ n (1 1 ${2:-1}); }"}
  ( cd "$run_dir/CFD"
    blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh >&2; die "blockMesh failed in $run_dir/CFD"; }
    if [ "$np" -gt 1 ]; then
      set_entry system/decomposeParDict numberOfSubdomains "$np"
      set_entry system/decomposeParDict method "$method"
      set_entry system/decomposeParDict coeffs "$coeffs"
      decomposePar -force > log.decomposePar 2>&1 || { tail -20 log.decomposePar >&2; die "decomposePar ($method) failed"; }
    fi )
  launch_solver "$run_dir" "$np" log.soilFoam
}

# launch_solver RUN_DIR NP LOG: soilFoam on the case as it is (a restarted run continues
# from its latest time: startFrom latestTime); log in RUN_DIR/CFD/LOG.
launch_solver() {
  local run_dir=$1 np=${2:-1} log=${3:-log.soilFoam}
  ( cd "$run_dir/CFD"
    if [ "$np" -gt 1 ]; then
      # More ranks than cores: shared-memory transport busy-polls and a waiting rank steals
      # the core of a working one (5x slower here); TCP waits in the kernel instead.
      local transport=()
      [ "$np" -gt "$(nproc)" ] && transport=(--mca btl self,tcp)
      mpirun --oversubscribe "${transport[@]}" -np "$np" "$SOILFOAM" -parallel 2>&1 | tee "$log" | grep -E '^progress|ERROR|FATAL|^--> ' || true
    else
      "$SOILFOAM" 2>&1 | tee "$log" | grep -E '^progress|ERROR|FATAL|^--> ' || true
    fi
    grep -q '^End' "$log" || { tail -30 "$log" >&2; die "soilFoam did not finish; log: $run_dir/CFD/$log"; }
    sed -n '/^Timing breakdown/,/total/p' "$log" )
}
