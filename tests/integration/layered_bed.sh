#!/usr/bin/env bash
# A layered bed of frozen grains under upward seepage (layered_bed/): every layer's drag is
# the Di Felice closure's at the layer's own porosity and the flux through it.
#   1. 1 mm sand, dt_DEM/tau_eff ~ 1e-3: within 1 % (the grains next to the porosity jumps
#      see the velocity the face fluxes carry, not the cell-centre U).
#   2. The same bed with dt_DEM/tau_eff ~ 1 and the drag law at every step (slip_tol 0):
#      within 0.1 % (the implicit drag keeps its steady state exact; grain_drag.hpp).
#   3. The flow driven by a velocity at the bottom patch, which lies in the dense layer
#      (n = 0.548): U is interstitial on the patches too, so interstitialInletVelocity
#      (U = q / n) lets in the superficial q, and a fixedValue U lets in n U; each face's
#      flux is that to 1e-6, and the drag the closure's within 1 %.
set -euo pipefail
out=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tools/case-functions.sh"
here="$root/tests/integration"

# run_bed NAME DT EVERY SLIP_TOL END TOL [BOTTOM_U FLUX]: BOTTOM_U replaces the bottom
# patch's velocity condition (its pressure then fixedFluxPressure); FLUX the superficial
# velocity each face must carry
run_bed() {
  local name=$1 dt=$2 every=$3 slip_tol=$4 end=$5 tol=$6 bottom_u=${7:-} flux=${8:-}
  local run="$out/$name"
  rm -rf "$run"; mkdir -p "$run/results"
  cp -r "$here/layered_bed/CFD" "$here/layered_bed/DEM" "$run/"
  local cfd="$run/CFD"
  set_entry "$cfd/system/controlDict" deltaT "$($PYTHON -c 'import sys; print(float(sys.argv[1]) * int(sys.argv[2]))' "$dt" "$every")"
  set_entry "$cfd/system/controlDict" endTime "$end"
  set_entry "$cfd/system/controlDict" writeInterval "$end"
  set_entry "$cfd/constant/couplingProperties" demVariables "{ dt $dt; every $every; slip_tol $slip_tol; }"
  if [ -n "$bottom_u" ]; then
    BC="$bottom_u" perl -pi -e 's/^(\s*bottom\s+)\{.*\}/$1\{ $ENV{BC} \}/' "$cfd/0/U"
    perl -pi -e 's/^(\s*bottom\s+)\{.*\}/$1\{ type fixedFluxPressure; value uniform 0; \}/' "$cfd/0/p"
    grep -qF "$bottom_u" "$cfd/0/U" || { echo "FAIL $name: could not set the bottom velocity"; return 1; }
  fi
  ( cd "$cfd" && blockMesh > log.blockMesh 2>&1 && timeout 300 "$SOILFOAM" > log.soilFoam 2>&1 ) \
    || { tail -20 "$cfd/log.soilFoam"; echo "FAIL $name: soilFoam failed"; return 1; }
  echo "$name:"
  "$PYTHON" "$here/layered_bed_check.py" "$run" "$tol" "$dt" $flux
}

failed=0
run_bed fine-step 1e-5 100 1e-3 0.1 0.01 || failed=1
run_bed long-step 8e-3 25 0 10 0.001 || failed=1
# q = 1e-3 m/s superficial: the pressure-driven runs' order of flux
run_bed interstitial-inlet 1e-5 100 1e-3 0.1 0.01 \
  "type interstitialInletVelocity; inletVelocity uniform (0 0 1e-3); value uniform (0 0 1e-3); alpha porosity;" 1e-3 || failed=1
run_bed fixed-velocity-inlet 1e-5 100 1e-3 0.1 0.01 "type fixedValue; value uniform (0 0 1e-3);" n0x1e-3 || failed=1
exit $failed
