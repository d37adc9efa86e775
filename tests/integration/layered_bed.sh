#!/usr/bin/env bash
# A layered bed of frozen grains under upward seepage (layered_bed/): every layer's drag is
# the Di Felice closure's at the layer's own porosity and the flux through it.
#   1. 1 mm sand, dt_DEM/tau_eff ~ 1e-3: within 1 % (the grains next to the porosity jumps
#      see the velocity the face fluxes carry, not the cell-centre U).
#   2. The same bed with dt_DEM/tau_eff ~ 1 and the drag law at every step (slip_tol 0):
#      within 0.1 % (the implicit drag keeps its steady state exact; grain_drag.hpp).
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tools/case-functions.sh"
here="$root/tests/integration"

# run_bed NAME DT EVERY SLIP_TOL END TOL
run_bed() {
  local name=$1 dt=$2 every=$3 slip_tol=$4 end=$5 tol=$6
  local run="$out/$name"
  rm -rf "$run"; mkdir -p "$run/results"
  cp -r "$here/layered_bed/CFD" "$here/layered_bed/DEM" "$run/"
  local cfd="$run/CFD"
  set_entry "$cfd/system/controlDict" deltaT "$($PYTHON -c 'import sys; print(float(sys.argv[1]) * int(sys.argv[2]))' "$dt" "$every")"
  set_entry "$cfd/system/controlDict" endTime "$end"
  set_entry "$cfd/system/controlDict" writeInterval "$end"
  set_entry "$cfd/constant/couplingProperties" demVariables "{ dt $dt; every $every; slip_tol $slip_tol; }"
  ( cd "$cfd" && blockMesh > log.blockMesh 2>&1 && timeout 300 "$SOILFOAM" > log.soilFoam 2>&1 ) \
    || { tail -20 "$cfd/log.soilFoam"; echo "FAIL $name: soilFoam failed"; return 1; }
  echo "$name:"
  "$PYTHON" "$here/layered_bed_check.py" "$run" "$tol" "$dt"
}

failed=0
run_bed fine-step 1e-5 100 1e-3 0.1 0.01 || failed=1
run_bed long-step 8e-3 25 0 10 0.001 || failed=1
exit $failed
