#!/usr/bin/env bash
# Granular column collapse in a viscous fluid (cases/granular_collapse) at its smoke size,
# run through its Allrun as a user runs it: a loose and a dense column of the same 600
# grains prepared by the case's own recipe, each released in the fluid of the experiment's
# Stokes number. Asserted: the recipe gives the experiment's two volume fractions (0.55 and
# 0.60, within 0.02: the spread of Rondon et al.'s loose and dense states), no grain is
# lost and each column starts at rest (analyse.py --check); the dense column's base pore
# pressure is negative (the skeleton must dilate to flow and sucks fluid in) and its
# run-out is shorter than the loose one's (compare.py --check); bad options are refused
# before anything is made.
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out"; mkdir -p "$out"
allrun="$root/cases/granular_collapse/Allrun"
source "$root/tests/integration/refused.sh"
bad "--packings 'medium': expected loose, dense or loose,dense" --packings medium
bad "--fluids 'viscous,air': expected viscous, water or dry" --fluids viscous,air
bad "--grains '50': expected a whole number >= 200" --grains 50
bad "--cell '1': expected a number >= 2" --cell 1
bad "--friction '0.5': expected two numbers >= 0, the sliding and the rolling friction" --friction 0.5
bad "--eta '0': expected a number > 0" --eta 0
bad "unknown option '--gate'" --gate 1

"$allrun" --smoke --out "$out/smoke" --check
/usr/bin/python3 - "$out/smoke" <<'PY'
import json, sys
ok = True
def need(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
phi = {}
for packing, target in (("loose", 0.55), ("dense", 0.60)):
    c = json.load(open("%s/%s/column.json" % (sys.argv[1], packing)))
    phi[packing] = c["phi0"]
    need(abs(c["phi0"] - target) <= 0.02, "the %s column's volume fraction %.3f is the experiment's %.2f within 0.02" % (packing, c["phi0"], target))
# the two states must straddle the critical fraction as the experiment's do (0.05 apart)
need(phi["dense"] - phi["loose"] >= 0.04, "dense minus loose volume fraction %.3f (at least 0.04)" % (phi["dense"] - phi["loose"]))
sys.exit(0 if ok else 1)
PY
