#!/usr/bin/env bash
# Exchange traffic per rank while grains churn (issue 17, part 3): the cloud with grains
# rained in above it and deleted below it (cases/cloud/Allrun --churn) on NP ranks (default
# 4, oversubscribed on this machine: counts only, no timings). Per rank and coupling step
# the messages, bytes, particles sent and received (processorN/exchange_0.csv), against the
# grain count: the traffic must follow the particles at the cuts and stay within the
# protocol's bound for them (tests/integration/cloud_churn.sh asserts it at every step).
#   bench/churn_traffic.sh [-np N] [--end T]   (defaults 4 ranks, the smoke run's 0.1 s)
#   -> bench/results/churn_traffic.csv (one row per rank), bench/results/churn_traffic.png
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/case-functions.sh"
np=4; end=()
while [ $# -gt 0 ]; do
  case "$1" in
    -np) opt_int np '>= 2' 'MPI ranks' "$@"; shift ;;
    --end) opt_number t '> 0' 'end time in s' "$@"; end=(--end "$t"); shift ;;
    -h|--help) print_usage "$0"; exit 0 ;;
    *) unknown_option "$1" "-np N, --end T" ;;
  esac
  shift
done
ensure_built
out=$here/results/churn_traffic/run      # bench/results/*/ holds the runs, not kept in git
mkdir -p "$(dirname "$out")"
log=$(dirname "$out")/allrun.log
SOILCFD_SKIP_BUILD=1 "$root/cases/cloud/Allrun" --smoke --churn -np "$np" "${end[@]}" --out "$out" > "$log" 2>&1 \
  || { tail "$log"; die "the churn run failed: $log"; }
$PYTHON "$here/churn_traffic.py" "$out/run/CFD" "$here/results/churn_traffic.csv"
