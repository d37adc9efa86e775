#!/usr/bin/env bash
# Adaptive coupling and the run-time guards on the two analytical benchmarks (issue 6):
#  1. settling, adaptive 10..1000 DEM steps per CFD step: the interval ends when the sphere
#     reaches the water (it enters within one minSteps interval of the analytical entry
#     time), the velocity error over the water phase stays within 1 % of v_t (RMS; the
#     fixed default every 100 gives 0.77 %) and it takes fewer than half the fixed
#     default's 400 CFD steps;
#  2. settling, fixed every 300: the sphere enters the water up to 3 ms unseen, a fifth of
#     its response time; the entry-lag guard must say so, with the number and a remedy;
#  3. consolidation, adaptive (the surcharge an event): the targets of issue 3 (T50, T90
#     within 10 %, settlement 5 %, |u/u0 - Terzaghi| <= 0.05 for T_v >= 0.1) through --check.
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"

"$root/cases/settling/Allrun" --smoke --adaptive 10,1000 --out "$out/settling-adaptive" > "$out/settling-adaptive.log"
/usr/bin/python3 - "$out/settling-adaptive" <<'PY'
import csv, json, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json")); p = json.load(open(d + "/parameters.json"))
rows = list(csv.DictReader(open(d + "/run/CFD/coupling_0.csv")))
first = next(float(r["t"]) for r in rows if int(r["particles_in_fluid"]) > 0)
lag = first - s["t_entry"]
print(f"adaptive settling: {len(rows)} CFD steps, RMS {100 * s['velocity_rms_error_over_vt']:.2f} % of v_t, "
      f"v_t {100 * s['terminal_velocity_rel_error']:+.2f} %, in the fluid {1e3 * lag:.3f} ms after the entry")
fail = []
if not -2e-5 <= lag <= 10 * p["dt_dem"] + 2e-5:
    fail.append(f"first coupling step in the fluid {lag} s after the entry (allowed: one minSteps interval)")
if s["velocity_rms_error_over_vt"] > 0.01 or abs(s["terminal_velocity_rel_error"]) > 0.01:
    fail.append("error above 1 %")
if len(rows) >= 200:
    fail.append(f"{len(rows)} CFD steps: not fewer than half of the fixed interval's 400")
sys.exit("FAIL: " + "; ".join(fail) if fail else 0)
PY

"$root/cases/settling/Allrun" --smoke --every 300 --out "$out/settling-every300" > "$out/settling-every300.log"
log="$out/settling-every300/run/CFD/log.soilFoam"
grep -F "coupling guard at" "$log" | grep -F "entry lag/tau_eff" | grep -qF "Remedy: every" \
  || { echo "FAIL: no entry-lag guard in $log"; exit 1; }
echo "guard: $(grep -F 'entry lag/tau_eff' "$log" | head -1 | sed 's/^ *//' | cut -c1-120)..."

"$root/cases/consolidation/Allrun" --smoke --adaptive 10,1000 --check --out "$out/consolidation-adaptive" \
  > "$out/consolidation-adaptive.log" || { tail -5 "$out/consolidation-adaptive.log"; exit 1; }
tail -4 "$out/consolidation-adaptive.log"
grep -F "(adaptive)" "$out/consolidation-adaptive/run/consolidation/CFD/log.soilFoam"
