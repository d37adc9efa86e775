#!/usr/bin/env bash
# Run time against error (issue 6) on the two benchmarks with analytical solutions:
#  - settling (smoke geometry: 5 cm of water, 0.4 s): DEM steps per CFD step x cell size
#    as a grid, then DEM timestep, void fraction, explicit drag one at a time around the
#    default (every 100, cells of 6 d, dt 1e-5 s, centre, implicit); error = the larger of
#    the terminal-velocity error and the RMS velocity error over the water phase (of v_t);
#  - consolidation (smoke: 50 spheres, 0.2 s): every 25 ... 1000, cell height 1.25 ... 5 d,
#    dt, void fraction, explicit drag; error = the larger of |T50| and |T90| errors against
#    Terzaghi (the pore-pressure deviation is kept in its own column);
#  - both with adaptive coupling (--adaptive MIN,MAX) at the default knobs.
# Each run is timed by soilFoam's own breakdown (the coupled run, without mesh generation).
#   bench/runtime_vs_error.sh            -> bench/results/runtime_vs_error.csv, bench/results/runtime_vs_error.png
#   bench/runtime_vs_error.sh --quick    the fixed-interval and adaptive runs at default knobs only
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/case-functions.sh"
quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    *) unknown_option "$1" "--quick" ;;
  esac
  shift
done
out=$here/results/runtime_vs_error
mkdir -p "$out"
csv=$here/results/runtime_vs_error.csv
echo "case,every,cell_d,dt_dem,void_fraction,implicit,adaptive,wall_s,soilfoam_s,coupling_steps,error,terminal_error,rms_error,T50_error,T90_error,max_dev" > "$csv"

row() {  # row CASE RESULTS_DIR SOILFOAM_LOG EVERY CELL DT VF IMPLICIT ADAPTIVE
  /usr/bin/python3 - "$@" >> "$csv" <<'PY'
import json, re, sys
case, d, log, every, cell, dt, vf, imp, ad = sys.argv[1:]
s = json.load(open(d + "/summary.json"))
text = open(log).read()
total = float(re.search(r"^\s*total\s+([0-9.]+) s", text, re.M).group(1))
steps = int(re.search(r"Coupled (\d+) CFD steps", text).group(1))
if case == "settling":
    te, rms = s["terminal_velocity_rel_error"], s["velocity_rms_error_over_vt"]
    err, wall, cols = max(abs(te), abs(rms)), s["wall_seconds"], f"{te},{rms},,,"
else:
    t50, t90, dev = s["T50_rel_error"], s["T90_rel_error"], s["max_dev_u_over_u0_Tv_ge_0.1"]
    err, wall, cols = max(abs(t50), abs(t90)), json.load(open(d + "/parameters.json"))["wall_seconds"], f",,{t50},{t90},{dev}"
print(f"{case},{every},{cell},{dt},{vf},{imp},{ad.replace(',', ':') or 'no'},{wall},{total},{steps},{err},{cols}")
PY
  tail -1 "$csv"
}
settling() {  # settling EVERY CELL DT VF IMPLICIT [ADAPTIVE]
  local ad=${6:-} tag="settling-e$1-c$2-dt$3-$4-$5${6:+-ad$6}"
  "$root/cases/settling/Allrun" --smoke --every "$1" --cell "$2" --dt "$3" --void-fraction "$4" \
    --implicit "$5" ${ad:+--adaptive "$ad"} --out "$out/$tag" > "$out/$tag.log" 2>&1 \
    || { echo "failed: $tag (see $out/$tag.log)"; return 0; }
  row settling "$out/$tag" "$out/$tag/run/CFD/log.soilFoam" "$1" "$2" "$3" "$4" "$5" "$ad"
}
consolidation() {  # consolidation EVERY CELL_HEIGHT DT VF IMPLICIT [ADAPTIVE]
  local ad=${6:-} tag="consolidation-e$1-c$2-dt$3-$4-$5${6:+-ad$6}"
  "$root/cases/consolidation/Allrun" --smoke --every "$1" --cell-height "$2" --dt "$3" --void-fraction "$4" \
    --implicit "$5" ${ad:+--adaptive "$ad"} --out "$out/$tag" > "$out/$tag.log" 2>&1 \
    || { echo "failed: $tag (see $out/$tag.log)"; return 0; }
  row consolidation "$out/$tag" "$out/$tag/run/consolidation/CFD/log.soilFoam" "$1" "$2" "$3" "$4" "$5" "$ad"
}

for e in 10 30 100 300 1000; do settling "$e" 6 1e-5 centre yes; done
settling 100 6 1e-5 centre yes 10,1000
settling 100 6 2e-5 centre yes 5,500
for e in 25 50 100 200 300 400 1000; do consolidation "$e" 1.25 2.5e-6 hat yes; done
consolidation 100 1.25 2.5e-6 hat yes 10,1000
consolidation 100 1.25 2.5e-6 hat yes 10,1000,pressureChange=0.04
if [ "$quick" = 0 ]; then
  for e in 10 30 100 300 1000; do for c in 3 5 10; do settling "$e" "$c" 1e-5 centre yes; done; done
  for dt in 5e-6 2e-5; do settling 100 6 "$dt" centre yes; done
  settling 100 6 1e-5 divided yes
  settling 100 6 1e-5 centre no
  settling 1000 6 1e-5 centre no
  settling 100 10 1e-5 centre yes 10,1000
  for c in 2.5 5; do consolidation 100 "$c" 2.5e-6 hat yes; done
  for dt in 1.25e-6 5e-6; do consolidation 100 1.25 "$dt" hat yes; done
  consolidation 100 1.25 2.5e-6 divided yes
  consolidation 100 1.25 2.5e-6 hat no
fi
/usr/bin/python3 "$here/pareto.py" "$csv" "$here/results/runtime_vs_error.png"
