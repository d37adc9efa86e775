#!/usr/bin/env bash
# Restart: a run stopped at its write time 0.05 s and resumed (Allrun --resume), and a
# run killed with SIGKILL just after that write and resumed from it, continue as if
# they had not stopped: the same as the uninterrupted run (REF) to round-off (1e-12 m/s,
# 1e-15 m: the DEM state is binary, the fields binary at 17 digits). On 2 ranks too, and
# with adaptive coupling (against the uninterrupted adaptive run).
set -euo pipefail
out=$1; ref=$2   # ref: folder with np1/ and np2/ runs of the cloud smoke (cloud_parallel.sh)
root=$(cd "$(dirname "$0")/../.." && pwd)
allrun=$root/cases/cloud/Allrun
cmp() { /usr/bin/python3 "$root/tests/integration/compare_runs.py" "$1" "$2" 1e-12 1e-15; }

# stopped at a write time, resumed
"$allrun" --smoke --end 0.05 --out "$out/stopped" > /dev/null
"$allrun" --resume --end 0.1 --out "$out/stopped"
cmp "$ref/np1" "$out/stopped"

# killed mid-run, resumed from the last write
rm -rf "$out/killed"   # a restart point left from an earlier run would trigger the kill too early
"$allrun" --smoke --out "$out/killed" > "$out/killed.log" 2>&1 &
allrun_pid=$!
# Kill it just after its write at 0.05 s (about half-way): once the restart point's
# manifest is there, which is written last and atomically. (LIGGGHTS buffers series.csv,
# so that file cannot tell.)
manifest=$out/killed/run/CFD/demRestart/0.05.manifest
for _ in $(seq 1200); do [ -s "$manifest" ] && break; sleep 0.05; done
killed=0
for p in $(pgrep -x soilFoam); do
  if [ "$(readlink "/proc/$p/cwd")" = "$out/killed/run/CFD" ]; then kill -9 "$p"; killed=1; fi
done
wait "$allrun_pid" || true
[ "$killed" = 1 ] || { echo "FAIL: the run finished before it could be killed"; exit 1; }
grep -q "soilFoam did not finish" "$out/killed.log" || { echo "FAIL: the killed run was not reported"; exit 1; }
echo "killed soilFoam after its 0.05 s write; restart points: $(ls "$out/killed/run/CFD/demRestart" | tr "\n" " ")"
"$allrun" --resume --end 0.1 --out "$out/killed"
cmp "$ref/np1" "$out/killed"

# on 2 ranks
"$allrun" --smoke -np 2 --end 0.05 --out "$out/stopped-np2" > /dev/null
"$allrun" --resume --end 0.1 --out "$out/stopped-np2"
cmp "$ref/np2" "$out/stopped-np2"

# adaptive coupling: the interval chosen at the restart time, the pressure of the step
# before and its peak carry over (demRestart/<t>.coupling), so the resumed run takes the
# same intervals as the uninterrupted one
"$allrun" --smoke --adaptive 10,1000 --out "$out/adaptive" > /dev/null
"$allrun" --smoke --adaptive 10,1000 --end 0.05 --out "$out/adaptive-stopped" > /dev/null
"$allrun" --resume --end 0.1 --out "$out/adaptive-stopped"
cmp "$out/adaptive" "$out/adaptive-stopped"
