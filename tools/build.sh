#!/usr/bin/env bash
# Installs what is missing (tools/bootstrap.sh), then configures and builds into build/.
# Incremental: a second call only checks and relinks what changed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/bootstrap.sh"
if [ ! -f "$root/build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
log="$root/build/build.log"
if ! cmake --build "$root/build" -j"$(nproc)" >"$log" 2>&1; then
  grep -E 'error|Error' -A3 "$log" | head -40 >&2
  echo "[build] failed; full log: $log" >&2
  exit 1
fi
echo "[build] soilFoam ready: $root/build/bin/soilFoam"
