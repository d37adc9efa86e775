#!/usr/bin/env bash
# A wet smoke pile at another gravity (Allrun --gravity 6.108, the buoyant weight's): Allrun
# --check asserts the base force = the weight less the fluid's force and the tank's total
# load = the pile's and the water's weight, each within 2 %, with LIGGGHTS' weight, the
# fluid's hydrostatic pressure and the analysis all at 6.108 (any one left at 9.81 is off by
# 61 %). Then fabric_history.py on the same pile: one row per contact dump, and its last
# row, the settled pile's core, the same anisotropy as analyze.py's summary (the same
# measure on the same dump: to round-off).
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out"
"$root/cases/sandpile/Allrun" --smoke --variant wet --gravity 6.108 --check --out "$out"
/usr/bin/python3 "$root/cases/sandpile/fabric_history.py" "$out/history.csv" "$out/wet"
/usr/bin/python3 - "$out" <<'PY'
import csv, glob, json, os, sys
out = sys.argv[1]
s = json.load(open(os.path.join(out, "wet", "summary.json")))
rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
dumps = len(glob.glob(os.path.join(out, "wet", "contacts.*.local")))
ok = True
def need(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
need(s["g"] == 6.108, "the pile's parameters hold g = %g (6.108)" % s["g"])
need(len(rows) == dumps, "fabric history: %d rows, one per contact dump (%d)" % (len(rows), dumps))
last, want = float(rows[-1]["anisotropy_xz"]), s["fabric_anisotropy_xz_core"]
need(abs(last - want) <= 1e-12 * max(1.0, abs(want)),
     "the history's last core anisotropy %.15g = the summary's %.15g" % (last, want))
sys.exit(0 if ok else 1)
PY
