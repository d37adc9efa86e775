#!/usr/bin/env bash
# Parallel efficiency of the coupling itself (issue 17, part 3): the cloud of 20736 grains
# (n = 0.9, no contacts) and the same lattice resting in contact (n = 0.4764), each coupled
# (cases/cloud/Allrun, both codes cut along x the same way: --split x) and LIGGGHTS alone
# (the same script and steps without the fix couple/soil), on 1 and 2 ranks, alternating,
# R times, the fastest of each counting. The coupling loses no efficiency of its own when
#   (T_coupled(1) / T_coupled(2)) / (T_LIGGGHTS(1) / T_LIGGGHTS(2)) >= 0.95.
# From the 2-rank runs' own figures (per coupling step: the work, the neighbour messages and
# bytes, the coupling's reductions) a model of the coupling's time per coupling step at 16,
# 128 and 1024 ranks (weak scaling, the 2-rank run's grains per rank), with the network's
# latency and bandwidth as stated assumptions.
#   bench/parallel_efficiency.sh [--end T] [--repeat R]   (defaults 0.02 s = 40 couplings, 3)
#   -> bench/results/parallel_efficiency.csv, bench/results/parallel_model.csv,
#      bench/results/parallel_efficiency.png
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/case-functions.sh"
source "$here/bench-functions.sh"
end_and_repeat_options "$@"
ensure_built
out=$here/results/parallel_efficiency
rm -rf "$out"; mkdir -p "$out"
for scene in "cloud 0.9 23" "packing 0.4764 0"; do
  read -r name n k0 <<< "$scene"
  for ((rep = 1; rep <= repeat; rep++)); do
    for np in 1 2; do
      run=$out/$name-np$np-rep$rep
      echo "parallel_efficiency: $name, $np rank(s), run $rep of $repeat"
      SOILCFD_SKIP_BUILD=1 "$root/cases/cloud/Allrun" --nxy 36 --n "$n" --k0 "$k0" --end "$end" -np "$np" --split x \
        --out "$run/coupled" > "$run.coupled.log" 2>&1 || { tail "$run.coupled.log"; die "coupled run failed: $run"; }
      dem_only "$run/coupled" "$run/demonly" "$end" "$np"
    done
  done
done
$PYTHON "$here/parallel_model.py" "$out" "$repeat" "$here/results"
