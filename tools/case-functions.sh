# Helpers shared by every case's Allrun (source it). Cases keep their physics in their own
# files; this only checks the options, builds, copies the case to a work folder and starts
# the programs.

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$root/tools/foam-env.sh"
PYTHON=/usr/bin/python3     # Debian's, which has numpy and matplotlib
# The case scripts in python import tools/plotting.py from here (a copied case, too).
export SOILCFD_TOOLS="$root/tools"
SOILFOAM="$root/build/bin/soilFoam"
# The calling script as the user knows it (cases/settling/Allrun), for messages.
PROG=$(realpath "$0" 2>/dev/null || echo "$0"); PROG=${PROG#"$root/"}

die() { echo "ERROR: $*" >&2; exit 2; }

# --- Options are data -------------------------------------------------------------------
# Every option value is checked here when it is parsed, before anything is built, created
# or deleted. Values never become code: arithmetic goes through calc (values as argv),
# files are edited with the values passed in the environment (set_entry).
#
# In an Allrun's option loop, "$@" being the remaining arguments:
#   --dt) opt_number dt '> 0' 'DEM timestep in s' "$@"; shift ;;
# sets dt to $2 or stops with "PROG: --dt '<value>': expected a number > 0 (DEM timestep in s)".

# opt_value EXPECTED OPTION [VALUE...]: stops unless OPTION has a value after it.
opt_value() {
  [ $# -ge 3 ] || die "$PROG: $2 needs a value: $1"
}

# need_number OPTION VALUE BOUNDS WHAT: VALUE must be a finite decimal number written as
# JSON, python, OpenFOAM and LIGGGHTS all read it (0.5, 1e-5; not .5, nan, inf, hex or an
# expression) within BOUNDS, a list of conditions such as '> 0' or '>= 0 < 1' ('' for any).
need_number() {
  local opt=$1 value=$2 bounds=$3 what=$4
  local expected="a number${bounds:+ $bounds}${what:+ ($what)}"
  [[ "$value" =~ ^-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][-+]?[0-9]+)?$ ]] \
    || die "$PROG: $opt '$value': expected $expected, written like 0.5 or 1e-5"
  $PYTHON - "$value" $bounds <<'PY' || die "$PROG: $opt '$value': expected $expected"
import math, operator, sys
x, conds = float(sys.argv[1]), sys.argv[2:]
ops = {">": operator.gt, ">=": operator.ge, "<": operator.lt, "<=": operator.le}
ok = math.isfinite(x) and all(ops[op](x, float(lim)) for op, lim in zip(conds[::2], conds[1::2]))
sys.exit(0 if ok else 1)
PY
}

# need_int OPTION VALUE BOUNDS WHAT: VALUE must be a whole number (digits only) within
# BOUNDS (as need_number's).
need_int() {
  local opt=$1 value=$2 bounds=$3 what=$4
  local expected="a whole number${bounds:+ $bounds}${what:+ ($what)}"
  [[ "$value" =~ ^-?[0-9]{1,9}$ ]] || die "$PROG: $opt '$value': expected $expected"
  local v=$((10#${value#-})) op lim
  if [ "${value:0:1}" = - ]; then v=$((-v)); fi
  set -- $bounds
  while [ $# -ge 2 ]; do
    op=$1 lim=$2; shift 2
    case "$op" in
      ">") [ "$v" -gt "$lim" ] ;; ">=") [ "$v" -ge "$lim" ] ;;
      "<") [ "$v" -lt "$lim" ] ;; "<=") [ "$v" -le "$lim" ] ;;
    esac || die "$PROG: $opt '$value': expected $expected"
  done
}

# need_choice OPTION VALUE CHOICE...: VALUE must be one of the CHOICEs.
need_choice() {
  local opt=$1 value=$2 c; shift 2
  for c in "$@"; do [ "$value" = "$c" ] && return 0; done
  local IFS=,; local list="$*"
  die "$PROG: $opt '$value': expected one of ${list//,/, }"
}

# need_word OPTION VALUE WHAT: a name (letters, digits, _) that soilFoam checks against its
# own list (e.g. a void-fraction model); refused here only if it could not be a name.
need_word() {
  [[ "$2" =~ ^[A-Za-z][A-Za-z0-9_]{0,63}$ ]] \
    || die "$PROG: $1 '$2': expected $3 (letters, digits and _, starting with a letter)"
}

# need_registered OPTION VALUE TABLE KEYWORD: VALUE must be one of the values TABLE's
# KEYWORD allows, as the adapter's registries list them (settings_doc --values); needs the
# build (ensure_built).
need_registered() {
  local opt=$1 value=$2 table=$3 keyword=$4 allowed
  allowed=$("$root/build/adapter/settings_doc" --values "$table" "$keyword") \
    || die "$PROG: cannot list the values of $table's $keyword (build/adapter/settings_doc)"
  grep -qx -- "$value" <<< "$allowed" && return 0
  allowed=$(paste -sd, <<< "$allowed")
  die "$PROG: $opt '$value': expected one of ${allowed//,/, } ($keyword in $table)"
}

# make_out OPTION DIR: makes the results folder DIR, or stops naming OPTION if it cannot.
make_out() {
  mkdir -p -- "$2" 2> /dev/null \
    || die "$PROG: $1 '$2': cannot make this folder (a read-only place, no permission, or a file in its path); choose another $1"
}

# need_adaptive OPTION SPEC: MIN,MAX[,key=value...] with MIN <= MAX whole numbers >= 1 and
# each value a number or a list of them, '(0.1 0.2)' (soilFoam checks the keywords).
need_adaptive() {
  local opt=$1 spec=$2 parts kv
  local num='-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][-+]?[0-9]+)?'
  local expected="MIN,MAX[,key=value...]: whole numbers 1 <= MIN <= MAX of DEM steps per CFD step, then adaptiveCoupling keywords with number values (docs/user/adaptive-coupling.md)"
  local IFS=,; read -r -a parts <<< "$spec"; unset IFS
  [ "${#parts[@]}" -ge 2 ] && [[ "${parts[0]}" =~ ^[0-9]{1,9}$ && "${parts[1]}" =~ ^[0-9]{1,9}$ ]] \
    && [ $((10#${parts[0]})) -ge 1 ] && [ $((10#${parts[0]})) -le $((10#${parts[1]})) ] \
    || die "$PROG: $opt '$spec': expected $expected"
  for kv in "${parts[@]:2}"; do
    [[ "$kv" =~ ^[A-Za-z]+=($num|\($num( $num)*\))$ ]] \
      || die "$PROG: $opt '$spec': '$kv' is not key=number; expected $expected"
  done
}

# Characters a results folder may not contain, and why: the path goes into OpenFOAM
# dictionaries as a quoted string and into LIGGGHTS commands through ${results}.
out_path_reason() {
  case "$1" in
    *"#"*) echo "'#' (LIGGGHTS reads the rest of a line after it as a comment)" ;;
    *'$'*) echo "'\$' (LIGGGHTS substitutes variables in a path)" ;;
    *[[:space:]]*) echo "a space (LIGGGHTS splits a command's path at it)" ;;
    *[\'\"\`\\]*) echo "quotes or a backslash (OpenFOAM and LIGGGHTS read them as string delimiters)" ;;
    *[{}\;]*) echo "'{', '}' or ';' (OpenFOAM reads them as dictionary syntax)" ;;
    *[[:cntrl:]]*) echo "a control character" ;;
  esac
}

# opt_out VAR OPTION [DIR...]: sets VAR to DIR as an absolute path (nothing created yet).
opt_out() {
  local var=$1; shift
  opt_value "a folder" "$@"
  case "$2" in -*|"") die "$PROG: $1 '$2': expected a folder (not an option or empty)" ;; esac
  local dir=$2; [[ "$dir" = /* ]] || dir="$PWD/$dir"
  printf -v "$var" '%s' "$dir"
}

# check_out OUT [RUN_DIR...]: after the options, before anything is created: stops if the
# results folder OUT has a character LIGGGHTS or OpenFOAM cannot take safely, or if a
# RUN_DIR the run would delete and make anew exists but was not made by an Allrun.
check_out() {
  local out=$1 reason; shift
  reason=$(out_path_reason "$out")
  [ -z "$reason" ] || die "$PROG: --out '$out': the results folder may not contain $reason; choose another --out"
  [ ! -e "$out" ] || [ -d "$out" ] || die "$PROG: --out '$out': exists and is not a folder; choose another --out"
  check_run_dirs "$@"
}

# opt_number VAR BOUNDS WHAT OPTION [VALUE...]: checks the value after OPTION (need_number)
# and sets VAR to it; opt_int the same for a whole number (leading zeros dropped: bash
# arithmetic reads 08 as a bad octal number).
opt_number() {
  local var=$1 bounds=$2 what=$3; shift 3
  opt_value "a number${bounds:+ $bounds} ($what)" "$@"
  need_number "$1" "$2" "$bounds" "$what"
  printf -v "$var" '%s' "$2"
}
opt_int() {
  local var=$1 bounds=$2 what=$3; shift 3
  opt_value "a whole number${bounds:+ $bounds} ($what)" "$@"
  need_int "$1" "$2" "$bounds" "$what"
  local v=$((10#${2#-})); if [ "${2:0:1}" = - ]; then v=$((-v)); fi
  printf -v "$var" '%s' "$v"
}

# opt_choice VAR 'CHOICE...' OPTION [VALUE...], opt_word VAR WHAT OPTION [VALUE...],
# opt_adaptive VAR OPTION [VALUE...]: the same with need_choice, need_word, need_adaptive.
opt_choice() {
  local var=$1 choices=$2; shift 2
  opt_value "one of ${choices// /, }" "$@"
  need_choice "$1" "$2" $choices
  printf -v "$var" '%s' "$2"
}
opt_word() {
  local var=$1 what=$2; shift 2
  opt_value "$what" "$@"
  need_word "$1" "$2" "$what"
  printf -v "$var" '%s' "$2"
}
opt_adaptive() {
  local var=$1; shift
  opt_value "MIN,MAX[,key=value...]" "$@"
  need_adaptive "$1" "$2"
  printf -v "$var" '%s' "$2"
}

# print_usage SCRIPT: the script's leading comment block, its usage (--help)
print_usage() { awk 'NR == 1 { next } /^#/ { print; next } { exit }' "$1"; }

# unknown_option OPTION ALLOWED: the message for an option the script does not know.
unknown_option() { die "$PROG: unknown option '$1'; allowed: $2"; }

# whole_steps T DT: T rounded to a whole number (at least 1) of CFD steps DT, so that
# soilFoam writes and ends where asked (it warns of an endTime or writeInterval between steps)
whole_steps() { calc 'float("%.12g" % (max(1, round(t / h)) * h))' t="$1" h="$2"; }

# calc EXPR [NAME=VALUE...]: prints python's EXPR (fixed text of the calling script) with
# each NAME bound to its VALUE as a number (whole numbers stay whole). The values are
# data: they never become part of the code.
calc() {
  $PYTHON - "$@" <<'PY'
import math, re, sys
expr, env = sys.argv[1], {"math": math}
for arg in sys.argv[2:]:
    name, value = arg.split("=", 1)
    env[name] = int(value) if re.fullmatch(r"-?[0-9]+", value) else float(value)
print(eval(expr, env))
PY
}

# elapsed START: seconds since START (date +%s.%N), to DIGITS (default 2) decimals.
elapsed() { calc 'round(now - start, digits)' now="$(date +%s.%N)" start="$1" digits="${2:-2}"; }

# Builds (and installs what is missing) unless SOILCFD_SKIP_BUILD=1.
ensure_built() {
  if [ "${SOILCFD_SKIP_BUILD:-0}" != 1 ] || [ ! -x "$SOILFOAM" ]; then
    bash "$root/tools/build.sh"
  fi
}

# --- Folders the tool makes -------------------------------------------------------------
# A run folder is deleted and made anew by each run into the same results folder. It
# carries a marker, so that a folder the tool did not make is never deleted.
RUN_MARKER=.soilcfd-run

# check_run_dirs DIR...: stops, before anything is created, if a DIR exists without the marker.
check_run_dirs() {
  local d
  for d in "$@"; do
    if [ -e "$d" ] || [ -L "$d" ]; then
      [ -d "$d" ] && [ ! -L "$d" ] && [ -f "$d/$RUN_MARKER" ] \
        || die "$PROG: $d exists and was not made by an Allrun (no $RUN_MARKER in it); move it away or choose another --out"
    fi
  done
}

# made_by_allrun DIR: true if DIR is a run folder the tool made.
made_by_allrun() { [ -f "$1/$RUN_MARKER" ]; }

# fresh_dir DIR: DIR deleted (only if the tool made it) and made anew, with the marker.
fresh_dir() {
  check_run_dirs "$1"
  rm -rf "$1"
  mkdir -p "$1"
  echo "made by $PROG; its next run into this folder deletes it and makes it anew" > "$1/$RUN_MARKER"
}

# clean_old_results OUT RUN_DIR PATTERN...: deletes OUT/PATTERN (a previous run's results)
# only if RUN_DIR shows that the tool ran there; a folder of the user's is left alone.
clean_old_results() {
  local out=$1 run_dir=$2 p; shift 2
  made_by_allrun "$run_dir" || return 0
  for p in "$@"; do rm -f -- "$out"/$p; done
}

# fresh_run_dir CASE_DIR RUN_DIR: copies CFD/ and DEM/ of the case into RUN_DIR (fresh_dir).
fresh_run_dir() {
  local case_dir=$1 run_dir=$2
  [ -d "$case_dir/CFD" ] || die "$case_dir: no CFD/ folder (an OpenFOAM case is needed)"
  [ -d "$case_dir/DEM" ] || die "$case_dir: no DEM/ folder (the LIGGGHTS script is needed)"
  fresh_dir "$run_dir"
  cp -r "$case_dir/CFD" "$case_dir/DEM" "$run_dir/"
}

# --- MPI on this node ---------------------------------------------------------------------
# mpi_local CMD ARGS...: CMD (mpirun, or an MPI program run alone) kept on this node: Open
# MPI's TCP transport (btl) and out-of-band channel (oob) use the loopback interface only,
# and ranks talk through shared memory (vader), so the TCP transport is not even loaded.
# (Open MPI 4.1's oob still binds its listening socket to every address; it connects and
# advertises loopback only.)
mpi_local() {
  env OMPI_MCA_btl=self,vader OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo "$@"
}

# mpi_run NP PROGRAM ARGS...: PROGRAM on NP ranks of this node (mpi_local). As root (CI,
# containers) mpirun refuses to start without explicit permission: given to this command only.
mpi_run() {
  local np=$1; shift
  local opts=(--oversubscribe)
  [ "$(id -u)" != 0 ] || opts+=(--allow-run-as-root)
  # More ranks than cores: shared-memory transport busy-polls and a waiting rank steals
  # the core of a working one (5x slower here); TCP (on loopback) waits in the kernel instead.
  [ "$np" -le "$(nproc)" ] || opts+=(--mca btl self,tcp)
  mpi_local mpirun "${opts[@]}" -np "$np" "$@"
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
  need_adaptive --adaptive "$spec"
  local IFS=, parts entries kv
  read -r -a parts <<< "$spec"
  entries="minSteps ${parts[0]}; maxSteps ${parts[1]};"
  for kv in "${parts[@]:2}"; do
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
      mpi_run "$np" "$SOILFOAM" -parallel 2>&1 | tee "$log" | grep -E '^progress|ERROR|FATAL|^--> ' || true
    else
      mpi_local "$SOILFOAM" 2>&1 | tee "$log" | grep -E '^progress|ERROR|FATAL|^--> ' || true
    fi
    grep -q '^End' "$log" || { tail -30 "$log" >&2; die "soilFoam did not finish; log: $run_dir/CFD/$log"; }
    sed -n '/^Timing breakdown/,/total/p' "$log" )
}
