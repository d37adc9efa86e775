#!/usr/bin/env bash
# The 3D sandpile (cases/sandpile/Allrun --3d) at smoke size, dry: 1500 grains from a
# conical hopper onto a rough square floor, the base stress read against radius over the
# inscribed round base. Allrun --check asserts no grain lost, the hopper empty and the base
# force = the weight within 2 % (the pile at rest). Asserted here from its summary: the
# rings of the radial profile hold at least 95 % of the base force (the pile lies on its
# round base; the rest is grains that bounced into the floor's corners, 2.0 % at this
# size), and the pile's centre of mass lies within one mean diameter of the hopper's axis
# (an axisymmetric source: 0.45 mm measured, d = 2.2 mm).
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out"
"$root/cases/sandpile/Allrun" --3d --smoke --variant dry --check --out "$out"
/usr/bin/python3 - "$out/dry/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
ok = True
def need(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
need(s["geometry"] == "cone", "the pile is 3D (geometry %s)" % s["geometry"])
need(s["base_force_in_profile"] >= 0.95, "the radial profile holds %.3f of the base force (>= 0.95)" % s["base_force_in_profile"])
d = 0.5 * (s["d1"] + s["d2"])
need(s["pile_centroid_off_axis"] <= d, "centre of mass %.2f mm off the axis (<= d = %.1f mm)"
     % (1e3 * s["pile_centroid_off_axis"], 1e3 * d))
sys.exit(0 if ok else 1)
PY
