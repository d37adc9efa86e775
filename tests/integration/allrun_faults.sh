#!/usr/bin/env bash
# Allrun options are data, never code: each bad option value, missing value, unknown
# option or unsafe results folder stops the Allrun at once (before any build, mesh or
# solver) with one message naming the Allrun, the option, the value and what is allowed;
# nothing is created or deleted (the tree of OUT and of cases/ is the same before and
# after; the python-injection target is never created; a user's folder is untouched).
# Then two real smoke runs: a results folder with unusual but safe characters keeps all
# output inside it, and a second run into it remakes the run folder it made and keeps
# the user's file next to it.
#   allrun_faults.sh OUT
set -uo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
rm -rf "$out/faults" "$out/user" "$out/smoke-"*    # this test's own fixtures from a previous run
mkdir -p "$out/faults"
passed=0; failed=0
pass() { echo "ok   $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1"; failed=$((failed + 1)); }

# The state a fault must not change: every path (and size) under OUT and cases/.
snapshot() { find "$out" "$root/cases" -printf '%p %s\n' 2>/dev/null | sort; }

# fault NAME CASE ARGS...: cases/CASE/Allrun ARGS must exit non-zero within 30 s without
# changing the snapshot, and print "ERROR: cases/CASE/Allrun:" and every string in MSG.
fault() {
  local name=$1 case=$2; shift 2
  local before after text rc p t0=$SECONDS
  before=$(snapshot)
  text=$(cd "$out/faults" && timeout 30 "$root/cases/$case/Allrun" "$@" 2>&1); rc=$?
  after=$(snapshot)
  local why=""
  [ "$rc" -ne 0 ] || why="exit 0"
  [ "$rc" -ne 124 ] || why="still running after 30 s"
  for p in "ERROR: cases/$case/Allrun:" "${MSG[@]}"; do
    grep -qF -- "$p" <<< "$text" || why="${why:+$why; }message lacks \"$p\""
  done
  [ "$before" = "$after" ] || why="${why:+$why; }files changed: $(diff <(echo "$before") <(echo "$after") | grep '^[<>]' | head -3 | tr '\n' ' ')"
  [ ! -e "$out/pwned" ] || why="${why:+$why; }the injected command ran ($out/pwned exists)"
  if [ -z "$why" ]; then pass "$name ($((SECONDS - t0)) s): $(grep -m1 ERROR <<< "$text" | cut -c1-150)"
  else fail "$name: $why"$'\n'"     output: $(tail -2 <<< "$text" | cut -c1-200)"; fi
}
o=$out/faults/run-here    # a results folder each fault must leave uncreated

# --- numbers: not a number, NaN, infinity, out of range, code ---------------------------------
MSG=("--dt '1e-5+__import__('os').system('touch $out/pwned')'" "expected a number > 0 (DEM timestep in s)")
fault settling_dt_python_injection settling --smoke --out "$o" --dt "1e-5+__import__('os').system('touch $out/pwned')"
MSG=("--dt '1e-5;touch $out/pwned'" "expected a number > 0")
fault settling_dt_shell_text settling --smoke --out "$o" --dt "1e-5;touch $out/pwned"
MSG=("--dt 'nan'" "expected a number > 0"); fault settling_dt_nan settling --smoke --out "$o" --dt nan
MSG=("--dt '0'" "expected a number > 0"); fault settling_dt_zero settling --smoke --out "$o" --dt 0
MSG=("--rho-p '-2650'" "expected a number > 0 (particle density in kg/m^3)"); fault settling_rho_negative settling --smoke --out "$o" --rho-p -2650
MSG=("--end '1e999'" "expected a number > 0 (end time in s)"); fault settling_end_overflows_to_inf settling --smoke --out "$o" --end 1e999
MSG=("--cell 'six'" "expected a number > 0"); fault settling_cell_not_a_number settling --smoke --out "$o" --cell six
MSG=("--every '2.5'" "expected a whole number >= 1 (DEM steps per CFD step)"); fault settling_every_fraction settling --smoke --out "$o" --every 2.5
MSG=("-np '0'" "expected a whole number >= 1 (MPI ranks)"); fault settling_np_zero settling --smoke --out "$o" -np 0
MSG=("--n 'inf'" "expected a number > 0 < 1 (porosity of the layer)"); fault cloud_porosity_inf cloud --smoke --out "$o" --n inf
MSG=("--n '1.5'" "expected a number > 0 < 1"); fault cloud_porosity_above_1 cloud --smoke --out "$o" --n 1.5
MSG=("--nxy '10'" "expected a multiple of 3"); fault cloud_nxy_not_multiple_of_3 cloud --smoke --out "$o" --nxy 10
MSG=("--k0 '-1'" "expected a whole number >= 0"); fault cloud_k0_negative cloud --smoke --out "$o" --k0 -1
MSG=("--end '0'" "expected a number > 0"); fault cloud_end_zero cloud --smoke --out "$o" --end 0
MSG=("--nu '0'" "expected a number > 0 (kinematic viscosity in m^2/s)"); fault consolidation_nu_zero consolidation --smoke --out "$o" --nu 0
MSG=("--t-load 'NaN'" "expected a number > 0"); fault consolidation_t_load_nan consolidation --smoke --out "$o" --t-load NaN
MSG=("--dt '0x10'" "expected a number > 0"); fault consolidation_dt_hex consolidation --smoke --out "$o" --dt 0x10
MSG=("--t-after '.5'" "expected a number > 0 (time after the surcharge in s), written like 0.5 or 1e-5")
fault consolidation_t_after_not_json consolidation --smoke --out "$o" --t-after .5
MSG=("--cell-height '3'" "whole cells"); fault consolidation_cell_height_not_dividing consolidation --smoke --out "$o" --cell-height 3
MSG=("-np 'two'" "expected a whole number >= 1"); fault consolidation3d_np_word consolidation3d --smoke --out "$o" -np two
MSG=("--seed '10008'" "expected a prime > 10000"); fault sandpile_seed_not_prime sandpile --smoke --out "$o" --seed 10008
MSG=("--seeds '10007,\$(touch $out/pwned)'" "expected primes > 10000, comma-separated")
fault sandpile_seeds_with_code sandpile --smoke --out "$o" --seeds "10007,\$(touch $out/pwned)"
MSG=("--gravity '9.81; rm x'" "expected a number > 0 <= 100 (gravity in m/s^2)"); fault sandpile_gravity_with_code sandpile --smoke --out "$o" --gravity "9.81; rm x"
MSG=("--youngs '2e7'" "expected a number >= 1e4 <= 1e7 (Young's modulus in Pa)"); fault sandpile_youngs_too_stiff sandpile --smoke --out "$o" --youngs 2e7

# --- choices, names, adaptive specs ----------------------------------------------------------
MSG=("--model 'C'" "expected one of A, B"); fault settling_model_unknown settling --smoke --out "$o" --model C
MSG=("--locate 'fast'" "expected one of auto, structured, general"); fault settling_locate_unknown settling --smoke --out "$o" --locate fast
MSG=("--split 'y'" "expected one of x, z"); fault cloud_split_unknown cloud --smoke --out "$o" --split y
MSG=("--method 'metis'" "expected one of simple, checkerboard"); fault cloud_method_unknown cloud --smoke --out "$o" --method metis
MSG=("--continuity 'maybe'" "expected one of yes, no"); fault consolidation_continuity_unknown consolidation --smoke --out "$o" --continuity maybe
MSG=("--variant 'moist'" "expected one of dry, dry-rolling, wet, wet-rolling, dry-air"); fault sandpile_variant_unknown sandpile --smoke --out "$o" --variant moist
MSG=("--void-fraction 'centre; demScript x'" "expected a void-fraction model name"); fault sandpile_void_fraction_dictionary_injection sandpile --smoke --out "$o" --void-fraction "centre; demScript x"
MSG=("--void-fraction 'centre; demScript x'" "expected a void-fraction model name (letters, digits and _")
fault settling_void_fraction_dictionary_injection settling --smoke --out "$o" --void-fraction "centre; demScript x"
MSG=("--void-fraction 'trilinaer'" "expected one of centre, divided, hat, overlap, smooth, trilinear (voidFraction in constant/couplingProperties)")
fault cloud_void_fraction_not_registered cloud --smoke --out "$o" --void-fraction trilinaer
MSG=("--void-fraction 'Hat'" "expected one of centre, divided"); fault consolidation_void_fraction_not_registered consolidation --smoke --out "$o" --void-fraction Hat
MSG=("--out '/proc/soilcfd-no/such'" "cannot make this folder"); fault settling_out_cannot_be_made settling --smoke --out /proc/soilcfd-no/such
MSG=("--adaptive '1000,10'" "1 <= MIN <= MAX"); fault settling_adaptive_min_above_max settling --smoke --out "$o" --adaptive 1000,10
MSG=("--adaptive '10,1000,forceChange=0.05; minSteps 1'" "is not key=number")
fault consolidation_adaptive_value_injection consolidation --smoke --out "$o" --adaptive "10,1000,forceChange=0.05; minSteps 1"

# --- missing values, unknown options ---------------------------------------------------------
MSG=("--check needs a value: a number > 0 (relative tolerance)"); fault settling_check_missing_value settling --smoke --out "$o" --check
MSG=("--every needs a value: a whole number >= 1"); fault consolidation_every_missing_value consolidation --smoke --out "$o" --every
MSG=("-np '--smoke'" "expected a whole number >= 1"); fault cloud_np_followed_by_option cloud --out "$o" -np --smoke
MSG=("unknown option '--grains'" "allowed: --smoke, --out DIR, --check, --generate, -np N"); fault consolidation3d_unknown_option consolidation3d --smoke --out "$o" --grains 3000
MSG=("unknown option '--dt'" "allowed: --variant NAME"); fault sandpile_unknown_option sandpile --smoke --out "$o" --dt 1e-5
MSG=("--out needs a value: a folder"); fault settling_out_missing_value settling --smoke --out
MSG=("--out '-np'" "expected a folder (not an option or empty)"); fault cloud_out_followed_by_option cloud --smoke --out -np 2

# --- results folders -------------------------------------------------------------------------
for c in '#' '$' ' ' "'" '"'; do
  case "$c" in '#') n=hash; r="'#' (LIGGGHTS reads the rest of a line after it as a comment)" ;;
               '$') n=dollar; r="'\$' (LIGGGHTS substitutes variables in a path)" ;;
               ' ') n=space; r="a space (LIGGGHTS splits a command's path at it)" ;;
               *) n=quote; [ "$c" = '"' ] && n=double_quote; r="quotes or a backslash" ;;
  esac
  MSG=("--out '$out/faults/a${c}b'" "the results folder may not contain $r")
  fault "settling_out_with_$n" settling --smoke --out "$out/faults/a${c}b"
done
MSG=("--out '$out/faults/x\$(touch $out/pwned)'" "may not contain '\$'")
fault consolidation_out_with_command_substitution consolidation --smoke --out "$out/faults/x\$(touch $out/pwned)"

# A user's own folder named like a run folder: refused, not deleted, before anything starts.
mkdir -p "$out/user/run" "$out/user/run/consolidation" "$out/user/wet"
for f in "$out/user/run/notes.txt" "$out/user/run/consolidation/notes.txt" "$out/user/wet/notes.txt"; do
  echo "the user's own file" > "$f"
done
MSG=("$out/user/run exists and was not made by an Allrun (no .soilcfd-run in it); move it away or choose another --out")
fault settling_out_onto_unmarked_run settling --smoke --out "$out/user"
MSG=("$out/user/run exists and was not made by an Allrun"); fault cloud_out_onto_unmarked_run cloud --smoke --out "$out/user"
MSG=("$out/user/run/consolidation exists and was not made by an Allrun")
fault consolidation_out_onto_unmarked_run consolidation --smoke --out "$out/user"
MSG=("$out/user/wet exists and was not made by an Allrun"); fault sandpile_out_onto_unmarked_variant sandpile --smoke --variant wet --out "$out/user"
echo "the user's own file" > "$out/user/file.txt"
MSG=("--out '$out/user/file.txt': exists and is not a folder"); fault cloud_out_is_a_file cloud --smoke --out "$out/user/file.txt"
MSG=("--resume: no run in '$out/faults/none' to continue"); fault cloud_resume_nothing cloud --resume --out "$out/faults/none"
kept=$(cat "$out/user/run/notes.txt" "$out/user/run/consolidation/notes.txt" "$out/user/wet/notes.txt" "$out/user/file.txt" 2>/dev/null | grep -c "the user's own file")
if [ "$kept" = 4 ]; then pass "user_files_untouched: the user's 4 files are still there"
else fail "user_files_untouched: $kept of 4 left"; fi

# --- two real smoke runs ---------------------------------------------------------------------
# A folder with unusual but safe characters (non-ASCII, ',', '+', '=', '@'): every output
# inside it, the run folder marked.
smoke="$out/smoke-été,+=@"
t0=$SECONDS
if (cd "$out/faults" && "$root/cases/settling/Allrun" --smoke --out "$smoke" > "$out/smoke-1.log" 2>&1) \
   && [ -s "$smoke/trajectory.csv" ] && [ -s "$smoke/summary.json" ] && [ -f "$smoke/run/.soilcfd-run" ] \
   && [ -z "$(ls -A "$out/faults")" ]; then
  pass "smoke_unusual_folder ($((SECONDS - t0)) s): trajectory, summary and marked run folder in $smoke, nothing elsewhere"
else fail "smoke_unusual_folder: see $out/smoke-1.log"; tail -3 "$out/smoke-1.log"; fi

# The same folder again: the run folder it made is made anew (a stale file in it goes),
# the user's file next to it stays.
echo "the user's own file" > "$smoke/notes.txt"; touch "$smoke/run/stale"
t0=$SECONDS
if "$root/cases/settling/Allrun" --smoke --out "$smoke" > "$out/smoke-2.log" 2>&1 \
   && [ ! -e "$smoke/run/stale" ] && [ -f "$smoke/run/.soilcfd-run" ] && [ -f "$smoke/notes.txt" ] && [ -s "$smoke/summary.json" ]; then
  pass "smoke_rerun_same_folder ($((SECONDS - t0)) s): its run folder remade, the user's file kept"
else fail "smoke_rerun_same_folder: see $out/smoke-2.log"; tail -3 "$out/smoke-2.log"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
