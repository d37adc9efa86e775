#!/usr/bin/env bash
# Consolidation smoke on 2 and 4 ranks (4 oversubscribed here): the targets met, and the
# same pore pressures, T50, T90 and settlement as on 1 rank (REF, consolidation_smoke's
# results; tolerances in consolidation_ranks.py).
set -euo pipefail
out=$1; ref=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
for np in 2 4; do
  "$root/cases/consolidation/Allrun" --smoke --check -np "$np" --out "$out/np$np" | grep -vE '^progress'
  /usr/bin/python3 "$root/tests/integration/consolidation_ranks.py" "$ref" "$out/np$np"
done
