#!/usr/bin/env bash
# Faults at launch and during the run: numbers out of range in every dictionary, keywords
# given twice, MPI launch mistakes, scripts that cannot be coupled, grains outside the mesh
# or lost, LIGGGHTS' own errors. Each must stop the run (non-zero exit) with one message on
# stderr naming the file or command, the keyword and value, and what is allowed or what to
# do; no stack trace, no build path, no garbage bytes; and nothing written before the fault
# may be lost. Each check edits a fresh copy of the settling case, like bad_input.sh.
set -uo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tools/case-functions.sh"
case_dir="$root/cases/settling"
failures=0; passed=0
script=../DEM/in.settling

fail() { echo "FAIL $1: $2"; failures=$((failures + 1)); }

# prepare NAME EDIT: a fresh case with its mesh, a file written before the run (which must
# survive it), then EDIT run in CFD/.
prepare() {
  local run="$out/$1"
  fresh_run_dir "$case_dir" "$run"
  mkdir -p "$run/results"
  echo "written before the run" > "$run/results/earlier.txt"
  ( cd "$run/CFD" && blockMesh > log.blockMesh 2>&1 && eval "$2" )
}

# assert_clean NAME LOG: no stack trace, floating-point trap, build path or garbage byte;
# OpenFOAM's fatal message at most once; the file written before is still there.
assert_clean() {
  local name=$1 log=$2 run="$out/$1"
  if grep -qE '^#[0-9]+ |^Floating point exception|sigFpe::|printStack|Process received signal' "$log"; then
    fail "$name" "stack trace or signal in the log"; return 1; fi
  if grep -qE "$root/(foam_solver|liggghts_fix|adapter)" "$log"; then
    fail "$name" "a build path in the log"; return 1; fi
  if LC_ALL=C grep -q '[^[:print:][:space:]]' "$log"; then
    fail "$name" "bytes that are not text in the log"; return 1; fi
  if [ "$(grep -c 'FOAM FATAL' "$log")" -gt 1 ]; then
    fail "$name" "the fatal message more than once"; return 1; fi
  if [ "$(cat "$run/results/earlier.txt" 2>/dev/null)" != "written before the run" ]; then
    fail "$name" "results/earlier.txt, written before the run, is lost"; return 1; fi
  return 0
}

# run_solver_logged NAME [LAUNCHER...]: soilFoam with stdout and stderr apart (as when a
# user pipes stdout), then both in log.soilFoam; exit status in $rc.
run_logged() {
  local name=$1; shift
  ( cd "$out/$name/CFD" && timeout 180 "$@" > log.stdout 2> log.stderr )
  rc=$?
  cat "$out/$name/CFD/log.stdout" "$out/$name/CFD/log.stderr" > "$out/$name/CFD/log.soilFoam"
}

# expect_error NAME EDIT PATTERN... : the run fails and stderr holds every PATTERN.
expect_error() {
  local name=$1 edit=$2; shift 2
  prepare "$name" "$edit"
  run_logged "$name" ${LAUNCH:-} "$SOILFOAM"
  local err="$out/$name/CFD/log.stderr"
  if [ $rc -eq 0 ]; then fail "$name" "soilFoam exited 0"; return 1; fi
  for pattern in "$@"; do
    if ! grep -qF -- "$pattern" "$err"; then
      fail "$name" "stderr lacks '$pattern'"; head -c 600 "$err"; echo; return 1
    fi
  done
  assert_clean "$name" "$out/$name/CFD/log.soilFoam" || return 1
  echo "ok   $name: $(grep -m1 -vE '^ *$|^-->|^---' "$err" | cut -c1-150)"
  passed=$((passed + 1))
}

tp=constant/transportProperties
cp=constant/couplingProperties
cd_=system/controlDict
set_tp() { echo "sed -i 's/^$1 .*/$1 $2;/' $tp"; }
set_cd() { echo "sed -i 's/^$1 .*/$1 $2;/' $cd_"; }
adaptive() { echo "printf 'adaptiveCoupling { $1 }\n' >> $cp"; }
positive="it must be a finite number > 0"

# --- constant/transportProperties: each would divide by zero in the drag or the fluid
expect_error nu_zero "$(set_tp nu 0)" "constant/transportProperties: nu = 0 is not allowed" "$positive" "m^2/s"
expect_error nu_negative "$(set_tp nu -1e-6)" "transportProperties: nu = -1e-06 is not allowed" "$positive"
expect_error nu_nan "$(set_tp nu nan)" "transportProperties: nu = nan is not allowed" "$positive"
expect_error nu_inf "$(set_tp nu inf)" "transportProperties: nu = inf is not allowed" "$positive"
expect_error rho_zero "$(set_tp rho 0)" "transportProperties: rho = 0 is not allowed" "$positive" "kg/m^3"
expect_error rho_negative "$(set_tp rho -1000)" "transportProperties: rho = -1000 is not allowed" "$positive"
expect_error rho_nan "$(set_tp rho nan)" "transportProperties: rho = nan is not allowed" "$positive"
expect_error rho_not_a_number "$(set_tp rho water)" "transportProperties: rho = 'water' is not a number"
expect_error nu_twice "echo 'nu 2e-6;' >> $tp" "transportProperties: keyword 'nu' is given twice" "line 5" "Keep one"
expect_error nu_missing "sed -i '/^nu /d' $tp" "transportProperties: keyword 'nu' is missing"

# --- constant/couplingProperties and adaptiveCoupling
expect_error min_porosity_zero "sed -i 's/^minPorosity .*/minPorosity 0;/' $cp" \
  "couplingProperties: minPorosity = 0 is not allowed" "in (0, 1)"
expect_error min_porosity_nan "sed -i 's/^minPorosity .*/minPorosity nan;/' $cp" \
  "couplingProperties: minPorosity = nan is not allowed" "in (0, 1)"
expect_error min_porosity_above_one "sed -i 's/^minPorosity .*/minPorosity 1.5;/' $cp" \
  "couplingProperties: minPorosity = 1.5 is not allowed" "in (0, 1)"
expect_error void_fraction_twice "echo 'voidFraction divided;' >> $cp" \
  "couplingProperties: keyword 'voidFraction' is given twice" "Keep one"
expect_error adaptive_min_steps_zero "$(adaptive 'minSteps 0;')" \
  "adaptiveCoupling: minSteps = 0 is not allowed" "whole number >= 1"
expect_error adaptive_min_steps_fraction "$(adaptive 'minSteps 2.5;')" \
  "adaptiveCoupling: minSteps = 2.5 is not allowed" "whole number >= 1"
expect_error adaptive_growth_inf "$(adaptive 'growth inf;')" \
  "adaptiveCoupling: growth = inf is not allowed" "finite number > 1"
expect_error adaptive_courant_nan "$(adaptive 'particleCourant nan;')" \
  "adaptiveCoupling: particleCourant = nan is not allowed" "$positive"
expect_error adaptive_force_change_negative "$(adaptive 'forceChange -0.1;')" \
  "adaptiveCoupling: forceChange = -0.1 is not allowed" "$positive"
expect_error adaptive_keyword_twice "$(adaptive 'minSteps 10; maxSteps 100; minSteps 20;')" \
  "couplingProperties: keyword 'minSteps' is given twice" "Keep one"

# --- system/controlDict: OpenFOAM's Time would divide by writeInterval or step by deltaT
expect_error write_interval_zero "$(set_cd writeInterval 0)" \
  "system/controlDict: writeInterval = 0 is not allowed" "$positive" "writeControl runTime"
expect_error write_interval_negative "$(set_cd writeInterval -0.1)" \
  "system/controlDict: writeInterval = -0.1 is not allowed" "$positive"
expect_error write_interval_nan "$(set_cd writeInterval nan)" \
  "system/controlDict: writeInterval = nan is not allowed" "$positive"
expect_error write_steps_fraction "$(set_cd writeControl timeStep) && $(set_cd writeInterval 0.5)" \
  "system/controlDict: writeInterval = 0.5 is not allowed" "whole number >= 1" "writeControl timeStep"
expect_error write_control_unknown "$(set_cd writeControl everyStep)" \
  "system/controlDict: writeControl 'everyStep' is not allowed" "allowed: timeStep" "runTime"
expect_error delta_t_zero "$(set_cd deltaT 0)" "system/controlDict: deltaT = 0 is not allowed" "$positive"
expect_error delta_t_negative "$(set_cd deltaT -1e-3)" "system/controlDict: deltaT = -0.001 is not allowed" "$positive"
expect_error delta_t_inf "$(set_cd deltaT inf)" "system/controlDict: deltaT = inf is not allowed" "$positive"
expect_error end_before_start "$(set_cd endTime -1)" \
  "system/controlDict: endTime = -1 is not after the start time 0" "Set endTime later than 0"
expect_error end_within_half_a_step "$(set_cd endTime 1e-4)" \
  "system/controlDict: endTime = 0.0001 is less than half a CFD step" "Set endTime to at least"
expect_error end_time_nan "$(set_cd endTime nan)" "system/controlDict: endTime = nan is not allowed" "finite number"
expect_error write_interval_twice "echo 'writeInterval 0.2;' >> $cd_" \
  "system/controlDict: keyword 'writeInterval' is given twice" "Keep one"
expect_error purge_write_negative "$(set_cd purgeWrite -1)" \
  "system/controlDict: purgeWrite = -1 is not allowed" "whole number >= 0"

# --- launch: several ranks without -parallel (each would solve the whole fluid)
LAUNCH="mpirun --oversubscribe --allow-run-as-root --mca btl self,tcp --mca btl_tcp_if_include lo --mca oob_tcp_if_include lo -np 2" expect_error two_ranks_without_parallel "true" \
  "soilFoam runs on 2 MPI ranks without -parallel" "decomposePar" "mpirun -np 2 soilFoam -parallel"

# --- scripts that cannot be coupled
expect_error script_runs_itself "echo 'run 500' >> $script" \
  "../DEM/in.settling: the script runs the DEM itself" "500 steps" "Remove the run command" "demPreRun on"
expect_error script_without_integrator "sed -i '/nve\/sphere/d' $script" \
  "../DEM/in.settling: no fix integrates the grains' motion" "fix integr all nve/sphere"
expect_error script_without_grains \
  "sed -i -e '/^create_atoms/d' -e '/^set /d' -e '/^velocity/d' -e '/^fix traj/d' $script" \
  "../DEM/in.settling: the script creates no grains and inserts none" "create_atoms"

# --- LIGGGHTS' own errors reach stderr (stdout is a separate file here), while the script
# is read and during the quiet coupled runs
expect_error liggghts_error_in_script "sed -i 's/^set             atom 1 diameter/set atom 1 diamter/' $script" \
  "LIGGGHTS stopped while reading ../DEM/in.settling (command: set atom 1 diamter" "ERROR: Illegal set command"
expect_error liggghts_error_in_quiet_run "sed -i 's#^variable vz equal vz\[1\]#variable vz equal vz[1]/(step-500)#' $script" \
  "LIGGGHTS stopped while running the coupled sub-cycles (command: run " "ERROR: Divide by 0 in variable formula" \
  && { rows=$(wc -l < "$out/liggghts_error_in_quiet_run/results/trajectory.csv")
       if [ "$rows" -ge 50 ]; then echo "ok   liggghts_error_in_quiet_run: $rows trajectory rows kept"; passed=$((passed + 1))
       else fail liggghts_error_in_quiet_run "trajectory rows lost ($rows)"; fi; }
expect_error results_folder_unwritable "rm -rf ../results_ro && mkdir ../results_ro && touch ../results_ro/blocked && sed -i 's#^variable results    index ../results#variable results index ../results_ro/blocked#' $script" \
  "LIGGGHTS stopped while reading ../DEM/in.settling" "ERROR" "Cannot open fix print file ../results_ro/blocked/trajectory.csv"

# --- Odd case paths. `$` (LIGGGHTS substitutes variables even in quotes) is refused before
# anything runs; `#` is quoted and non-ASCII letters pass, and the DEM state lands inside the
# case. White space, which OpenFOAM's file names cannot hold, is refused before OpenFOAM starts.
name='dollar_$HOME_in_path'
prepare "$name" "$(set_cd endTime 0.1)"
run_logged "$name" "$SOILFOAM"
if [ $rc -eq 0 ]; then fail dollar_in_path "exit 0"
elif ! grep -qF "holds '\$', which LIGGGHTS would read" "$out/$name/CFD/log.soilFoam" \
  || ! grep -qF 'move the case to a path without' "$out/$name/CFD/log.soilFoam"; then
  fail dollar_in_path "no message naming the '\$'"; grep -m3 -E 'ERROR|FATAL' -A3 "$out/$name/CFD/log.soilFoam"
elif [ -e "$out/$name/CFD/demRestart" ] && [ -n "$(ls -A "$out/$name/CFD/demRestart")" ]; then
  fail dollar_in_path "a DEM state was written"
elif assert_clean "$name" "$out/$name/CFD/log.soilFoam"; then
  echo "ok   dollar_in_path: $(grep -m1 -o "the case's folder.*holds '.'" "$out/$name/CFD/log.soilFoam" | cut -c1-120)"; passed=$((passed + 1))
fi
for name in 'hash#in_path' 'non-ASCII_été_path'; do
  prepare "$name" "$(set_cd endTime 0.1)"
  run_logged "$name" "$SOILFOAM"
  if [ $rc -ne 0 ]; then fail "$name" "exit $rc"; grep -m3 -E 'ERROR|FATAL' -A3 "$out/$name/CFD/log.soilFoam"
  elif [ ! -s "$out/$name/CFD/demRestart/0.1.restart" ] || [ ! -s "$out/$name/CFD/demRestart/0.1.manifest" ]; then
    fail "$name" "no DEM restart point inside the case"
  else echo "ok   $name: the DEM state is in the case ($(ls "$out/$name/CFD/demRestart" | tr '\n' ' '))"; passed=$((passed + 1)); fi
done

# expect_refusal NAME PATTERN COMMAND...: COMMAND, run in NAME's case, fails with PATTERN on stderr
expect_refusal() {
  local name=$1 pattern=$2; shift 2
  run_logged "$name" "$@"
  if [ $rc -eq 0 ]; then fail "$name" "exit 0"
  elif ! grep -qF -- "$pattern" "$out/$name/CFD/log.stderr"; then fail "$name" "stderr lacks '$pattern'"
  elif assert_clean "$name" "$out/$name/CFD/log.soilFoam"; then
    echo "ok   $name: $(grep -m1 -F -- "$pattern" "$out/$name/CFD/log.stderr" | cut -c1-120)"; passed=$((passed + 1))
  fi
}
prepare 'white space in path' "true"
expect_refusal 'white space in path' "holds white space, which OpenFOAM's file names cannot" "$SOILFOAM"
prepare parallel_on_one_rank "true"
expect_refusal parallel_on_one_rank "soilFoam -parallel runs on one rank here" "$SOILFOAM" -parallel

# --- a grain pushed out of the box mid-run (LIGGGHTS told to ignore lost atoms): the fix
# names it at the reneighbouring where LIGGGHTS would drop it, with its position and speed,
# and the trajectory written until then stays
expect_error grain_lost_mid_run \
  "printf 'variable kick equal (time>0.05)*2.0\nfix push all addforce v_kick 0 0\nthermo_modify lost ignore\n' >> $script" \
  "particle 1 left the DEM domain at step" "box x from 0 to 0.042 m" "which no wall holds" \
  && { rows=$(wc -l < "$out/grain_lost_mid_run/results/trajectory.csv")
       if [ "$rows" -gt 400 ]; then echo "ok   grain_lost_mid_run: $rows trajectory rows kept"; passed=$((passed + 1))
       else fail grain_lost_mid_run "trajectory rows lost ($rows)"; fi; }

# --- a mesh that does not cover the grains (narrower than the DEM box): the sphere would
# fall dry beside it
expect_error mesh_beside_grains "sed -i 's/^width .*/width   0.02;/' system/blockMeshDict && blockMesh > log.blockMesh 2>&1" \
  "1 of 1 grains lie outside the CFD mesh at the start (first: id 1 at (0.021, 0.021, 0.14) m; mesh from (0, 0, 0) to (0.02, 0.02, 0.12) m), beside or below it" \
  "Make the mesh cover the DEM region or move the grains"

# --- grains above the mesh at the start: a warning with the counts (the settling sphere is
# released in air above the water), and the run goes on (exit 0)
name=grains_outside_mesh_warning
prepare $name "$(set_cd endTime 0.005)"
run_logged $name "$SOILFOAM"
if [ $rc -ne 0 ]; then fail $name "exit $rc"
elif ! grep -qF "Warning: 1 of 1 grains lie outside the CFD mesh at the start (first: id 1 at (0.021, 0.021, 0.14) m; mesh from (0, 0, 0) to (0.042, 0.042, 0.12) m)" "$out/$name/CFD/log.stdout"; then
  fail $name "no warning with the counts, the first grain and the mesh's bounds"
elif assert_clean $name "$out/$name/CFD/log.soilFoam"; then
  echo "ok   $name: exit 0 with the warning"; passed=$((passed + 1))
fi

# expect_warning NAME EDIT PATTERN: the run goes on (exit 0) and its output says PATTERN
expect_warning() {
  local name=$1 edit=$2 pattern=$3
  prepare "$name" "$edit"
  run_logged "$name" "$SOILFOAM"
  if [ $rc -ne 0 ]; then fail "$name" "exit $rc"
  elif ! grep -qF -- "$pattern" "$out/$name/CFD/log.soilFoam"; then fail "$name" "no warning '$pattern'"
  elif assert_clean "$name" "$out/$name/CFD/log.soilFoam"; then
    echo "ok   $name: exit 0 with: $(grep -m1 -F -- "$pattern" "$out/$name/CFD/log.soilFoam" | cut -c1-150)"; passed=$((passed + 1))
  fi
}
# expect_no_warning NAME EDIT PATTERN WHAT: the run goes on (exit 0) and its output never says
# PATTERN (WHAT: the case, for the message)
expect_no_warning() {
  local name=$1 edit=$2 pattern=$3 what=$4
  prepare "$name" "$edit"
  run_logged "$name" "$SOILFOAM"
  if [ $rc -ne 0 ]; then fail "$name" "exit $rc"
  elif grep -qF -- "$pattern" "$out/$name/CFD/log.soilFoam"; then fail "$name" "'$pattern' with $what"
  else echo "ok   $name: $what, no '$pattern'"; passed=$((passed + 1)); fi
}
# A drag law beyond the Reynolds numbers it holds for (the sphere enters water at Re_p ~ 600)
expect_warning drag_law_beyond_its_range "$(set_cd endTime 0.1) && sed -i 's/drag difelice/drag stokes/' $script" \
  "drag stokes is used at Re_p = "
# A mesh in millimetres beside a DEM in metres: the grain is still inside it
expect_warning mesh_in_millimetres "$(set_cd endTime 0.01) && sed -i 's/^FoamFile.*/&\nscale 1000;/' system/blockMeshDict && blockMesh > log.blockMesh 2>&1" \
  "the CFD mesh spans 42 m and the DEM box 0.042 m (1000 times): are both in metres?"
# A demVariables name the script never uses (a typo of rho_p): the script's own value stays
expect_warning dem_variable_unused "$(set_cd endTime 0.01) && sed -i 's/^demVariables .*/demVariables { rhop 5000; }/' constant/couplingProperties" \
  "demVariables: 'rhop' is not used by ../DEM/in.settling"
# An endTime between two fixed CFD steps: the run ends before it, without a write there (said)
expect_warning end_time_between_steps "$(set_cd endTime 0.0105)" \
  "system/controlDict: endTime 0.0105 is 10.5 CFD steps (deltaT 0.001) after the start time 0, not a whole number: the run ends at t = 0.01"
# A non-orthogonal mesh (the block's top face narrowed on one side: the cells lean by up to
# 2.66 degrees, as checkMesh reads it): untested, one of 12.9 degrees diverged (said)
expect_warning mesh_non_orthogonal "$(set_cd endTime 0.005) && sed -i 's/^    (0      0      \$depth)/    (0.006  0      \$depth)/; s/^    (0      \$width \$depth)/    (0.006  \$width \$depth)/' system/blockMeshDict && blockMesh > log.blockMesh 2>&1" \
  "Warning: constant/polyMesh: the mesh is non-orthogonal (2.6582522 degrees at most, checkMesh's 'Mesh non-orthogonality Max')"
# A writeInterval in seconds between two steps: the writes fall at uneven times (said, with them)
expect_warning write_interval_between_steps "$(set_cd endTime 0.006) && $(set_cd writeControl runTime) && $(set_cd writeInterval 0.0015)" \
  "system/controlDict: writeInterval 0.0015 is 1.5 CFD steps (deltaT 0.001), not a whole number: with writeControl runTime the fields are written at the step nearest each multiple of it, t = 0.001 0.003 0.004 0.006 ..."
written=$(cd "$out/write_interval_between_steps/CFD" && ls -d 0.0* | tr '\n' ' ')
if [ "$written" = "0.001 0.003 0.004 0.006 " ]; then echo "ok   write_interval_between_steps_times: written at $written, as said"; passed=$((passed + 1))
else fail write_interval_between_steps_times "written at '$written', the warning said 0.001 0.003 0.004 0.006"; fi
# A dictionary copied in with $name and a keyword of it set again (OpenFOAM's override, as in
# measuring.md's function objects) is no keyword given twice: the run goes on
expect_warning dictionary_copied_and_overridden "$(set_cd endTime 0.01) && printf 'sampleBase { a 1; b 2; }\nsampleTop { \$sampleBase; b 3; }\n' >> $cd_" \
  "End"
# Grains in cells of under two diameters (the sphere released in water, cells of 1.02 x 1.02
# x 6 mm, 1.85 d): their porosity is no average, said once; with the case's cells of 6 d, not
expect_warning grains_in_fine_cells "$(set_cd endTime 0.005) && sed -i 's/^demVariables .*/demVariables { drop -0.01; }/' constant/couplingProperties && sed -i 's/^nx .*/nx 41;/' system/blockMeshDict && blockMesh > log.blockMesh 2>&1" \
  "at t = 0 s, 1 of 1 grains in the fluid lie in cells smaller than 2 of their diameters (the finest: a grain of 0.001 m at (0.021, 0.021, 0.11) m whose porosity averages over 0.0018465484 m, 1.85 diameters"
expect_no_warning grains_in_coarse_cells "$(set_cd endTime 0.005) && sed -i 's/^demVariables .*/demVariables { drop -0.01; }/' constant/couplingProperties" \
  "cells smaller than" "cells of 6 d"
# A tube one cell across (1.2 x 1.2 x 3 mm cells, 1.63 d) is a 1D model, as the consolidation
# column: its porosity is the tube's, not warned of
expect_no_warning column_one_cell_across "$(set_cd endTime 0.005) && sed -i 's/^demVariables .*/demVariables { drop -0.01; width 0.0012; }/' constant/couplingProperties && sed -i 's/^nx .*/nx 1;/; s/^nz .*/nz 40;/; s/^width .*/width 0.0012;/' system/blockMeshDict && blockMesh > log.blockMesh 2>&1" \
  "cells smaller than" "a tube one cell across"
# -case naming a case elsewhere: the script's relative paths would be read from here
prepare case_elsewhere "true"
if msg=$(cd "$out" && "$SOILFOAM" -case "$out/case_elsewhere/CFD" 2>&1); then fail case_elsewhere "exit 0"
elif echo "$msg" | grep -qF "start soilFoam inside the case folder instead"; then
  echo "ok   case_elsewhere: $(echo "$msg" | grep -m1 ERROR | cut -c1-120)"; passed=$((passed + 1))
else fail case_elsewhere "no message saying where to start soilFoam"; fi

# --- The order of the script's fixes must not change the result: gravity defined after the
# coupling fix (it is then initialised after it), or with a variable magnitude, gives the same
# trajectory as the shipped script to round-off (it once lost the buoyancy until the first write).
order_run() {
  prepare "$1" "$(set_cd endTime 0.25) && $(set_cd writeInterval 0.25) && $2"
  run_logged "$1" "$SOILFOAM"
  [ $rc -eq 0 ] || fail "$1" "exit $rc"
}
order_run order_reference "true"
order_run order_gravity_after_fix "sed -i '/^fix gravi /d; s/^fix cfd .*/&\nfix gravi all gravity 9.81 vector 0.0 0.0 -1.0/' $script"
order_run order_gravity_variable "sed -i 's/^fix gravi .*/variable gmag equal 9.81\nfix gravi all gravity v_gmag vector 0.0 0.0 -1.0/' $script"
for name in order_gravity_after_fix order_gravity_variable; do
  if dv=$("$PYTHON" - "$out/order_reference/results/trajectory.csv" "$out/$name/results/trajectory.csv" <<'PY'
import csv, sys
a, b = (list(csv.DictReader(open(f))) for f in sys.argv[1:])
assert len(a) == len(b) and len(a) > 1000, (len(a), len(b))
print(max(abs(float(x["vz"]) - float(y["vz"])) for x, y in zip(a, b)))
PY
  ) && "$PYTHON" -c 'import sys; sys.exit(0 if float(sys.argv[1]) <= 1e-12 else 1)' "$dv"; then
    echo "ok   $name: the same trajectory as the shipped order (max |dvz| = $dv m/s)"; passed=$((passed + 1))
  else fail "$name" "trajectory differs from the shipped order (max |dvz| = $dv m/s)"; fi
done

echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
