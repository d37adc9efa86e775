#!/usr/bin/env bash
# Restart: a run stopped at its write time 0.05 s and resumed (Allrun --resume), and a
# run killed with SIGKILL after 0.06 s and resumed from its last write, continue as if
# they had not stopped: the same as the uninterrupted run (REF) to round-off (1e-12 m/s,
# 1e-15 m: the DEM state is binary, the fields binary at 17 digits). On 2 ranks too.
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
"$allrun" --smoke --out "$out/killed" > "$out/killed.log" 2>&1 &
allrun_pid=$!
series=$out/killed/series.csv
for _ in $(seq 600); do
  if [ -f "$series" ] && awk -F, '$1+0 >= 0.06 {found=1} END {exit !found}' "$series"; then break; fi
  sleep 0.1
done
killed=0
for p in $(pgrep -x soilFoam); do
  if [ "$(readlink "/proc/$p/cwd")" = "$out/killed/run/CFD" ]; then kill -9 "$p"; killed=1; fi
done
wait "$allrun_pid" || true
[ "$killed" = 1 ] || { echo "FAIL: the run finished before it could be killed"; exit 1; }
grep -q "soilFoam did not finish" "$out/killed.log" || { echo "FAIL: the killed run was not reported"; exit 1; }
echo "killed soilFoam after t = 0.06 s; latest write: $(ls "$out/killed/run/CFD/demRestart")"
"$allrun" --resume --end 0.1 --out "$out/killed"
cmp "$ref/np1" "$out/killed"

# on 2 ranks
"$allrun" --smoke -np 2 --end 0.05 --out "$out/stopped-np2" > /dev/null
"$allrun" --resume --end 0.1 --out "$out/stopped-np2"
cmp "$ref/np2" "$out/stopped-np2"
