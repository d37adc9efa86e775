#!/usr/bin/env bash
# Bad input gets one clear error naming the file or command, the keyword and what is
# allowed, and the run stops (non-zero exit) without losing what was already written.
# Each check edits a fresh copy of the settling case, runs soilFoam and greps its output.
set -uo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tools/case-functions.sh"
case_dir="$root/cases/settling"
failures=0; passed=0

# expect_error NAME EDIT_COMMAND PATTERN... : the run must fail and print every PATTERN.
expect_error() {
  local name=$1 edit=$2; shift 2
  local run="$out/$name"
  rm -rf "$run"    # this test's own folder (one from before run folders were marked, too)
  fresh_run_dir "$case_dir" "$run"
  mkdir -p "$run/results"
  ( cd "$run/CFD" && blockMesh > log.blockMesh 2>&1 && eval "$edit" )
  ( cd "$run/CFD" && timeout 120 "$SOILFOAM" > log.soilFoam 2>&1 )
  local rc=$?
  if [ $rc -eq 0 ]; then
    echo "FAIL $name: soilFoam exited 0"; failures=$((failures + 1)); return
  fi
  if grep -qE 'sigHandler|^#[0-9]+  ' "$run/CFD/log.soilFoam"; then  # OpenFOAM's stack trace
    echo "FAIL $name: crashed with a stack trace"; failures=$((failures + 1)); return
  fi
  if grep -E 'ERROR' "$run/CFD/log.soilFoam" | grep -qF "$root/"; then
    echo "FAIL $name: a message names the build's source path"; failures=$((failures + 1)); return
  fi
  for pattern in "$@"; do
    if ! grep -qF -- "$pattern" "$run/CFD/log.soilFoam"; then
      echo "FAIL $name: message lacks '$pattern'"; sed -n '/ERROR\|FATAL/,+4p' "$run/CFD/log.soilFoam" | head -8
      failures=$((failures + 1)); return
    fi
  done
  echo "ok   $name: $(grep -m1 -E 'ERROR|unknown|does not|left|not found|must' "$run/CFD/log.soilFoam" | cut -c1-160)"
  passed=$((passed + 1))
}

script=../DEM/in.settling
expect_error unknown_fix_keyword \
  "sed -i 's/couple\/soil every \${every}/couple\/soil every \${every} dragg difelice/' $script" \
  "fix cfd all couple/soil" "unknown keyword 'dragg'" "allowed keywords: every N"
expect_error malformed_every \
  "sed -i 's/couple\/soil every \${every}/couple\/soil every ten/' $script" \
  "every = 'ten' is not allowed" "a whole number in [1, 1000000]"
fix_edit() { echo "sed -i 's/couple\/soil every \${every}/couple\/soil every \${every} $1/' $script"; }
expect_error fix_slip_tol_nan "$(fix_edit 'slip_tol nan')" \
  "slip_tol = nan is not allowed: it must be a finite number in [0, 0.1)"
expect_error fix_slip_tol_inf "$(fix_edit 'slip_tol inf')" \
  "slip_tol = inf is not allowed: it must be a finite number in [0, 0.1)"
expect_error fix_slip_tol_negative "$(fix_edit 'slip_tol -1e-3')" \
  "slip_tol = -0.001 is not allowed: it must be a finite number in [0, 0.1)"
expect_error fix_every_zero \
  "sed -i 's/couple\/soil every \${every}/couple\/soil every 0/' $script" \
  "every = 0 is not allowed: it must be a whole number in [1, 1000000]"
expect_error fix_every_fraction \
  "sed -i 's/couple\/soil every \${every}/couple\/soil every 2.5/' $script" \
  "every = 2.5 is not allowed: it must be a whole number in [1, 1000000]"
expect_error fix_keyword_twice "$(fix_edit 'every 50')" \
  "keyword 'every' is given twice; give it once"
expect_error fix_keyword_without_value "sed -i 's/implicit \${implicit}$/implicit \${implicit} slip_tol/' $script" \
  "keyword 'slip_tol' needs a value" "allowed keywords: every N"
expect_error fix_bad_switch "$(fix_edit 'continuity 1')" \
  "continuity = '1' is not allowed: it must be yes or no"
expect_error dem_units_not_si "sed -i 's/^units .*/units lj/' $script" \
  "the script's units are 'lj', the coupling works in SI" "units si"
expect_error dem_two_gravity_fixes "sed -i 's/^fix gravi .*/&\nfix gravi2 all gravity 9.81 vector 0.0 0.0 -1.0/' $script" \
  "more than one 'fix gravity' (gravi, gravi2)"
expect_error dem_freeze_before_fix "sed -i 's/^fix cfd .*/fix hold all freeze\n&/' $script" \
  "'fix hold freeze' is defined before this fix" "define it after the couple/soil fix"
expect_error folding_integrator_freeze \
  "sed -i -e 's/^fix integr all nve\/sphere$/fix integr all nve\/sphere\/soil/' -e 's/^fix cfd .*/&\nfix hold all freeze/' $script" \
  "'fix hold freeze' sets the force of grains that 'fix integr nve/sphere/soil' integrates" \
  "integrate the grains it holds with nve/sphere"
expect_error folding_integrator_aveforce \
  "sed -i -e 's/^fix integr all nve\/sphere$/fix integr all nve\/sphere\/soil/' -e 's/^fix cfd .*/&\nfix even all aveforce NULL NULL 0.0/' $script" \
  "'fix even aveforce' sets the force of grains that 'fix integr nve/sphere/soil' integrates"
expect_error folding_integrators_overlap \
  "sed -i -e 's/^fix integr all nve\/sphere$/group grain id 1\nfix integr all nve\/sphere\/soil\nfix integr2 grain nve\/sphere\/soil/' $script" \
  "'fix integr nve/sphere/soil' and 'fix integr2 nve/sphere/soil' both integrate some grains" "get their drag twice" \
  "give each grain one integrator"
# A grain under two integrators moves twice per step: LIGGGHTS only warns in its log (which
# soilFoam's quiet DEM does not show), and the settling came out 9 % slow; refused
expect_error integrators_overlap \
  "sed -i -e 's/^fix integr all nve\/sphere$/&\nfix integr2 all nve/' $script" \
  "'fix integr nve/sphere' and 'fix integr2 nve' both integrate some grains, which then move twice per step" \
  "give each grain one integrator"
expect_error folding_integrator_overlaps_nve_sphere \
  "sed -i -e 's/^fix integr all nve\/sphere$/fix integr all nve\/sphere\/soil\nfix integr2 all nve\/sphere/' $script" \
  "'fix integr nve/sphere/soil' and 'fix integr2 nve/sphere' both integrate some grains"
# Boundary conditions the pressure equation cannot honour: fixed U and p on one patch (the
# fixed velocity does not flow), and water let in where it cannot leave (the pressure
# equation has no solution and the solver returns one that breaks continuity)
expect_error overspecified_patch \
  "sed -i 's/surface { type pressureInletOutletVelocity; value uniform (0 0 0); }/surface { type fixedValue; value uniform (0 0 0); }/' 0/U" \
  "patch 'surface' fixes both the velocity (U fixedValue) and the pressure (p fixedValue)" "Fix one of them"
expect_error water_without_way_out \
  "sed -i 's/surface { type pressureInletOutletVelocity; value uniform (0 0 0); }/surface { type fixedValue; value uniform (0 0 -0.001); }/' 0/U && sed -i 's/surface { type fixedValue; value uniform 0; }/surface { type zeroGradient; }/' 0/p" \
  "the pore water's volume does not balance" "Net outflow per patch: walls 0 surface -" "give the water a way out"
# Dimensions written in the files: OpenFOAM alone aborts with a stack trace, naming no file
expect_error viscosity_with_dynamic_dimensions \
  "sed -i 's/^nu      1e-06;/nu      [1 -1 -1 0 0 0 0] 1e-03;/' constant/transportProperties" \
  "constant/transportProperties: nu = '[ 1 -1 -1 0 0 0 0 ] 0.001': its dimensions must be [0 2 -1 0 0 0 0] (m^2/s)"
expect_error pressure_in_pascal \
  "sed -i 's/^dimensions      \[0 2 -2 0 0 0 0\];/dimensions      [1 -1 -2 0 0 0 0];/' 0/p" \
  "0/p: dimensions [1 -1 -2 0 0 0 0] are not allowed; they must be [0 2 -2 0 0 0 0]" "kinematic excess pore pressure"
expect_error unknown_model \
  "sed -i 's/model \${model}/model C/' $script" "model: unknown value 'C'" "allowed: A" "B ("
expect_error unknown_drag \
  "sed -i 's/drag difelice/drag ergun/' $script" "drag: unknown value 'ergun'" "difelice (" "stokes ("
expect_error unknown_dictionary_keyword \
  "sed -i 's/^voidFraction /voidfraction /' constant/couplingProperties" \
  "couplingProperties: unknown keyword 'voidfraction'" "allowed keywords: demScript NAME, voidFraction"
expect_error bad_void_fraction \
  "sed -i 's/^voidFraction  centre/voidFraction  gauss/' constant/couplingProperties" \
  "voidFraction: unknown value 'gauss'" "centre (" "divided ("
expect_error bad_interpolation \
  "printf 'interpolation cellpoint;\n' >> constant/couplingProperties" \
  "interpolation: unknown value 'cellpoint'" "cell (" "cellPoint ("
expect_error smooth_without_radius \
  "sed -i 's/^voidFraction  centre/voidFraction  smooth/' constant/couplingProperties" \
  "smoothRadius"
expect_error missing_dem_script \
  "sed -i 's#in.settling#in.nothere#' constant/couplingProperties" \
  "LIGGGHTS input script '../DEM/in.nothere' not found" "demScript"
expect_error missing_entry \
  "sed -i '/^demScript/d' constant/couplingProperties" "demScript" "couplingProperties"
expect_error inconsistent_time_steps \
  "sed -i 's/^deltaT .*/deltaT 2e-3;/' system/controlDict" \
  "system/controlDict: deltaT = 0.002 s does not match" "100 DEM steps x 1e-05 s = 0.001 s" "every"
expect_error adaptive_unknown_keyword \
  "printf 'adaptiveCoupling { minSteps 10; maxSteps 1000; courant 0.5; }\n' >> constant/couplingProperties" \
  "couplingProperties: adaptiveCoupling: unknown keyword 'courant'" "allowed keywords: minSteps N (default 10), maxSteps N (default 1000), particleCourant X"
expect_error adaptive_bounds \
  "printf 'adaptiveCoupling { minSteps 100; maxSteps 10; }\n' >> constant/couplingProperties" \
  "adaptiveCoupling: maxSteps must be an integer >= minSteps (100)"

# Restarts: a later start time without its DEM state, and a script that does not read it.
expect_error restart_without_dem_state \
  "cp -r 0 0.1 && sed -i 's/^startFrom .*/startFrom latestTime;/' system/controlDict" \
  "the run starts at t = 0.1" "there is no DEM state for t = 0.1 (no demRestart/0.1.manifest)" \
  "start again from t = 0"
expect_error restart_script_ignores_it \
  "cp -r 0 0.1 && mkdir demRestart && echo state > demRestart/0.1.restart && echo 'nextSteps 100;' > demRestart/0.1.coupling && /usr/bin/python3 $root/tests/integration/sign_restart_point.py demRestart 0.1 && sed -i 's/^startFrom .*/startFrom latestTime;/' system/controlDict && echo 'rows of the run resumed' > ../results/trajectory.csv" \
  "this run resumes at t = 0.1" "never names \${restart_file}" "restarted == 1"
if [ "$(cat "$out/restart_script_ignores_it/results/trajectory.csv" 2>/dev/null)" = "rows of the run resumed" ]; then
  echo "ok   restart_script_ignores_it: the resumed run's trajectory.csv kept"; passed=$((passed + 1))
else echo "FAIL restart_script_ignores_it: the resumed run's trajectory.csv was overwritten"; failures=$((failures + 1)); fi

# A particle leaving the DEM domain: the box top is lowered below the release point... no:
# the particle is thrown sideways out of the box. Rows of trajectory.csv written before the
# error must still be there.
expect_error particle_leaves_domain \
  "sed -i 's/^velocity        all set 0.0 0.0 0.0/velocity all set 0.5 0.0 0.0/' $script" \
  "particle 1 left the DEM domain" "fix wall/gran"
rows=$(wc -l < "$out/particle_leaves_domain/results/trajectory.csv" 2>/dev/null || echo 0)
if [ "$rows" -gt 10 ]; then echo "ok   particle_leaves_domain: $rows trajectory rows kept"; passed=$((passed + 1))
else echo "FAIL particle_leaves_domain: trajectory rows lost ($rows)"; failures=$((failures + 1)); fi

# A missing case folder, as the user meets it through Allrun.
if msg=$("$case_dir/Allrun" --out "$out/nocase" --smoke --cell 2>&1); then
  echo "FAIL allrun_bad_option: exit 0"; failures=$((failures + 1))
else echo "ok   allrun_bad_option: $(echo "$msg" | tail -1)"; passed=$((passed + 1)); fi
if msg=$(cd "$out" && "$SOILFOAM" -case "$out/no-such-case" 2>&1); then
  echo "FAIL missing_case_folder: exit 0"; failures=$((failures + 1))
elif echo "$msg" | grep -q "no-such-case"; then echo "ok   missing_case_folder: names the folder"; passed=$((passed + 1))
else echo "FAIL missing_case_folder: message does not name the folder"; failures=$((failures + 1)); fi

echo "bad_input: $passed passed, $failures failed"
[ "$failures" -eq 0 ]
