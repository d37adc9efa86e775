#!/usr/bin/env bash
# Sandpile ensemble driver (cases/sandpile/ensemble) at smoke size: two variants (dry, wet)
# x two seeds, two piles at a time. Asserted from the piles' summaries: no grain lost, the
# hopper empty, the base force carries the weight less the fluid's force (2 %: the pile at
# rest); wet, the total base load (contacts + pore water) carries the pile's and the water's
# weight (2 %: the tank at rest); the coarse-grained stress field carries the load at half
# the height (2 %); the table has both variants with their standard errors. Then the
# resume: the same command again runs nothing; with one pile's summary removed (a pile
# stopped mid-run) it runs that pile only. Bad options (a void fraction no registry has, a
# collection where no study is) are refused before anything is made.
# A pile not at rest (run without --check) is left out of the table, named, and so is a pile
# whose Allrun failed.
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out"; mkdir -p "$out"
ens="$root/cases/sandpile/ensemble"
source "$root/tests/integration/refused.sh"
allrun=$ens
err=$("$ens" --smoke 2>&1 >/dev/null) && rc=0 || rc=$?
[ "$rc" = 2 ] && [[ "$err" == *"--out DIR is required"* ]] \
  || { echo "FAIL: ensemble --smoke: exit $rc, '$err' (expected exit 2 and '--out DIR is required')"; exit 1; }
echo "ok   refused: ensemble --smoke -> $err"
bad "--variants 'dry,moist': expected dry, dry-rolling, wet or wet-rolling" --variants dry,moist
bad "--seeds '0': expected a whole number >= 1" --seeds 0
bad "--contacts 'linear': expected hooke, hertz or hooke,hertz" --contacts linear
bad "--void-fraction 'trilinaer': expected one of centre, divided, hat, overlap, smooth, trilinear" --void-fraction trilinaer
bad "holds no study (no ensemble.settings)" --collect
args=(--smoke --variants dry,wet --seeds 2 --jobs 2 --check --out "$out/study")
"$ens" "${args[@]}"
/usr/bin/python3 - "$out/study" <<'PY'
import glob, json, sys
ok = True
def need(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
piles = [json.load(open(f)) for f in glob.glob(sys.argv[1] + "/hooke/*/*/summary.json")]
need(len(piles) == 4, "%d piles (4 expected)" % len(piles))
for p in piles:
    name = "%s seed %s" % (p["variant"], p["seed"])
    need(p["grains_lost"] == 0 and p["grains_left_in_hopper"] == 0, name + ": no grain lost, the hopper empty")
    need(abs(p["base_force_over_weight_less_fluid_force"] - 1) <= 0.02,
         name + ": base force / (weight - fluid force) = %.4f" % p["base_force_over_weight_less_fluid_force"])
    if p["wet"]:
        # the tank at rest: contacts + the water's pressure on the floor (less its hydrostatic
        # part) carry the grains' buoyant weight; 2 % is the dynamic head of the water still
        # moving at 1 s (about 1 Pa against 48 Pa); a jet through the surface gave +28 %
        tank = p["base_load_less_hydrostatic_over_weights_less_hydrostatic"]
        need(abs(tank - 1) <= 0.02, name + ": total base load less hydrostatic / buoyant weight = %.4f" % tank)
    # static equilibrium: the coarse-grained field at half the height carries the load a field
    # smoothed by its kernel (w = 0.5 d) carries there; 2 % for the grid (w/4, bilinear) and
    # the 5-point rule along each branch
    cg = json.load(open(glob.glob(sys.argv[1] + "/hooke/%s_%s/%s/coarse_grained.json" % (p["variant"], p["seed"], p["variant"]))[0]))
    b = cg["widths"]["0.5"]["force_balance"][1]
    need(abs(b["ratio"] - 1) <= 0.02, name + ": coarse-grained sigma_zz at half the height carries %.3f of the load there" % b["ratio"])
e = json.load(open(sys.argv[1] + "/ensemble.json"))
need(sorted(e["groups"]["hooke"]) == ["dry", "wet"] and all(g["dip_ratio"]["n"] == 2 for g in e["groups"]["hooke"].values()),
     "the table has both variants, two piles each")
sys.exit(0 if ok else 1)
PY
again=$("$ens" "${args[@]}")
again=${again%%$'\n'*}
[[ "$again" == *"4 done, 0 to run"* ]] || { echo "FAIL the same command again: '$again' (expected 4 done, 0 to run)"; exit 1; }
echo "ok   resumed with nothing to do: $again"
rm "$out/study/hooke/wet_67867979/wet/summary.json"
again=$("$ens" "${args[@]}")
[[ "$again" == *"3 done, 1 to run"* && "$again" == *"wet seed 67867979: ok"* ]] \
  || { echo "FAIL after a pile lost its summary: '$again' (expected 3 done, 1 to run, and that pile run)"; exit 1; }
echo "ok   a stopped pile is run again, the others kept: ${again%%$'\n'*}"
# A pile that ran and failed (its --check, here its status set so) is named in the table as
# left out when the study is collected, not silently missing from it.
echo failed > "$out/study/hooke/dry_67867979/status"
coll=$("$ens" --smoke --variants dry,wet --seeds 2 --out "$out/study" --collect 2>&1)
grep -q "Left out, failing the pile checks: hooke dry seed 67867979" "$out/study/ensemble.md" \
  && /usr/bin/python3 -c "import json, sys; e = json.load(open(sys.argv[1])); sys.exit(not (e['groups']['hooke']['dry']['dip_ratio']['n'] == 1 and [p['seed'] for p in e['left_out']] == [67867979]))" "$out/study/ensemble.json" \
  || { echo "FAIL a failed pile is not named as left out: '$coll'"; exit 1; }
echo "ok   a failed pile is named as left out: $(grep -o 'left out hooke dry seed 67867979.*' <<< "$coll")"
echo ok > "$out/study/hooke/dry_67867979/status"
# A pile that is not at rest is no sample: at gravity 0.5 the smoke pile is still forming
# after its second of flow (its base force read 1.69 times its weight). Run without --check, the pile's Allrun passes, analyze.py warns and
# lists the failure in its summary, and the table leaves the pile out, naming it.
low=$("$ens" --smoke --variants dry --seeds 1 --gravity 0.5 --jobs 1 --out "$out/low" 2>&1) && rc=0 || rc=$?
[ "$rc" != 0 ] && [[ "$low" == *"left out hooke dry seed 67867967"*"not within 2 %"* ]] \
  && [[ "$low" == *"every pile fails its checks"* ]] \
  || { echo "FAIL a pile not at rest: exit $rc, '$low' (expected it left out, named, and no table)"; exit 1; }
grep -q "WARNING: sandpile dry: this pile fails the checks" "$out/low/hooke/dry_67867967/log.allrun" \
  || { echo "FAIL a pile not at rest: analyze.py's warning is not in $out/low/hooke/dry_67867967/log.allrun"; exit 1; }
echo "ok   a pile not at rest is left out of the table and named: $(grep -o 'left out.*' <<< "$low" | head -1)"
