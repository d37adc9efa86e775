#!/usr/bin/env bash
# Run time against error (issue 6), settling benchmark so far: the knobs that trade cost
# for accuracy, one at a time around the default (every 100, cells of 6 d, dt 1e-5 s,
# centre void fraction, implicit drag) and every x cell size as a grid, each run timed
# and compared with the analytical settling (terminal velocity error, and the RMS velocity
# error over the water phase, in units of v_t). Smoke geometry (5 cm of water, 0.4 s).
#   bench/runtime_vs_error.sh          -> bench/results/runtime_vs_error.csv, .png
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
out=$here/results/runtime_vs_error
mkdir -p "$out"
csv=$here/results/runtime_vs_error.csv
echo "case,every,cell_d,dt_dem,void_fraction,implicit,wall_s,soilfoam_s,terminal_error,rms_error" > "$csv"
run() {  # run EVERY CELL DT VF IMPLICIT
  local tag="e$1-c$2-dt$3-$4-$5"
  "$root/cases/settling/Allrun" --smoke --every "$1" --cell "$2" --dt "$3" --void-fraction "$4" \
    --implicit "$5" --out "$out/$tag" > "$out/$tag.log" 2>&1 || { echo "failed: $tag (see $out/$tag.log)"; return 0; }
  /usr/bin/python3 - "$out/$tag" "$1" "$2" "$3" "$4" "$5" >> "$csv" <<'PY'
import json, re, sys
d, every, cell, dt, vf, imp = sys.argv[1:]
s = json.load(open(d + "/summary.json"))
log = open(d + "/run/CFD/log.soilFoam").read()
total = float(re.search(r"^\s*total\s+([0-9.]+) s", log, re.M).group(1))
print(f"settling,{every},{cell},{dt},{vf},{imp},{s['wall_seconds']},{total},"
      f"{s['terminal_velocity_rel_error']},{s['velocity_rms_error_over_vt']}")
PY
  tail -1 "$csv"
}
for e in 10 30 100 300 1000; do for c in 3 5 6 10; do run "$e" "$c" 1e-5 centre yes; done; done
for dt in 5e-6 2e-5; do run 100 6 "$dt" centre yes; done
run 100 6 1e-5 divided yes
run 100 6 1e-5 centre no
run 1000 6 1e-5 centre no
/usr/bin/python3 "$here/pareto.py" "$csv" "$here/results/runtime_vs_error.png"
