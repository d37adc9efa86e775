# Coupled integration tests: real Debian LIGGGHTS, OpenFOAM and Open MPI, started as a
# user starts them (through the case's Allrun or soilFoam itself).
set(OUT ${CMAKE_BINARY_DIR}/test-runs)
set(SMOKE bash ${CMAKE_CURRENT_SOURCE_DIR}/settling_smoke.sh)

# Terminal velocity within 1 % of the analytical value (tolerance: settling_smoke.sh)
add_test(NAME settling_smoke_serial COMMAND ${SMOKE} ${OUT}/settling-serial 1 "")
add_test(NAME settling_smoke_model_A COMMAND ${SMOKE} ${OUT}/settling-model-A 1 "" --model A)
# Same trajectory as serial: 2 ranks to the linear solvers' convergence; the general
# locator finds the same cells as the structured one, so to round-off.
add_test(NAME settling_smoke_parallel COMMAND ${SMOKE} ${OUT}/settling-np2 2 ${OUT}/settling-serial)
add_test(NAME settling_general_locate COMMAND ${SMOKE} ${OUT}/settling-general 1 ${OUT}/settling-serial --locate general)
set_tests_properties(settling_general_locate PROPERTIES ENVIRONMENT "SETTLING_TRAJECTORY_TOL=1e-12;SOILCFD_SKIP_BUILD=1")
add_test(NAME bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh ${OUT}/bad-input)
# Allrun options are data: 51 bad options and results folders stopped before anything runs,
# nothing created or deleted; two smoke runs into an unusual folder (allrun_faults.sh)
add_test(NAME allrun_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/allrun_faults.sh ${OUT}/allrun-faults)
set_tests_properties(allrun_faults PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 300)
# nve/sphere/soil (the drag folded into the half-kick) on all, on a group and beside
# nve/sphere: a sliding, spinning grain's path identical to nve/sphere's (tolerance 0)
add_test(NAME folded_integrator COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/folded_integrator.sh ${OUT}/folded-integrator)
set_tests_properties(folded_integrator PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 300)
# Faults at launch and during the run (numbers, keywords twice, MPI launch, scripts that
# cannot be coupled, grains outside the mesh or lost, LIGGGHTS' errors): one clear message each
add_test(NAME launch_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/launch_faults.sh ${OUT}/launch-faults)
set_tests_properties(launch_faults PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 900)

set_tests_properties(settling_smoke_parallel settling_general_locate PROPERTIES DEPENDS settling_smoke_serial)
set_tests_properties(settling_smoke_serial settling_smoke_model_A settling_smoke_parallel bad_input
                     PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1")
set_tests_properties(settling_smoke_serial settling_smoke_model_A settling_smoke_parallel
                     settling_general_locate bad_input PROPERTIES LABELS integration TIMEOUT 600)

# 1D consolidation against Terzaghi with c_v measured on the packing (targets of issue 3:
# T50, T90 within 10 %, settlement within 5 %, |u/u0 - Terzaghi| <= 0.05 for T_v >= 0.1)
add_test(NAME consolidation_smoke
         COMMAND ${CMAKE_SOURCE_DIR}/cases/consolidation/Allrun --smoke --check --out ${OUT}/consolidation)
set_tests_properties(consolidation_smoke PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1"
                     LABELS integration TIMEOUT 600)

# 3D column of ~3000 polydisperse spheres with a servo-controlled permeable plate:
# T50, T90 within 10 % and settlement within 5 % of Terzaghi, c_v measured on the packing.
add_test(NAME consolidation3d_smoke
         COMMAND ${CMAKE_SOURCE_DIR}/cases/consolidation3d/Allrun --smoke --check --out ${OUT}/consolidation3d)
set_tests_properties(consolidation3d_smoke PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1"
                     LABELS integration TIMEOUT 900)

# Sandpile, four variants at smoke size: no grain lost, hopper emptied, and the base carries
# the pile's weight less the fluid's force on it (momentum balance of a pile at rest) to 2 %.
add_test(NAME sandpile_smoke
         COMMAND ${CMAKE_SOURCE_DIR}/cases/sandpile/Allrun --smoke --check --out ${OUT}/sandpile)
set_tests_properties(sandpile_smoke PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1"
                     LABELS integration TIMEOUT 900)
# The same balances at another gravity (--gravity 6.108, the buoyant weight's), and the
# fabric history of that pile against its summary (sandpile_gravity.sh).
add_test(NAME sandpile_gravity COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sandpile_gravity.sh ${OUT}/sandpile-gravity)
set_tests_properties(sandpile_gravity PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1"
                     LABELS integration TIMEOUT 600)

# Parallel (issue 5): results independent of the rank count, point-to-point exchange.
# Settling on 4 ranks, oversubscribed: the same trajectory as serial (0.1 % of v_t).
add_test(NAME settling_smoke_parallel4 COMMAND ${SMOKE} ${OUT}/settling-np4 4 ${OUT}/settling-serial)
set_tests_properties(settling_smoke_parallel4 PROPERTIES DEPENDS settling_smoke_serial
                     ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 1500)
add_test(NAME consolidation_parallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consolidation_parallel.sh ${OUT}/consolidation-parallel ${OUT}/consolidation)
set_tests_properties(consolidation_parallel PROPERTIES DEPENDS consolidation_smoke
                     ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 1500)
# A cloud of 5184 grains on 1, 2, 4 ranks: hindered settling within 1 %, the same grain by grain.
add_test(NAME cloud_parallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cloud_parallel.sh ${OUT}/cloud)
# Stopped and resumed, killed (SIGKILL) and resumed: the same as uninterrupted to round-off.
add_test(NAME cloud_restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cloud_restart.sh ${OUT}/cloud-restart ${OUT}/cloud)
set_tests_properties(cloud_restart PROPERTIES DEPENDS cloud_parallel)
set_tests_properties(cloud_parallel cloud_restart PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1"
                     LABELS integration TIMEOUT 1200)
# Restart points under faults: damaged, foreign or incomplete states refused with the file
# named, failed writes (small tmpfs, read-only bind mount: needs root) stop the run with
# the OS error, SIGKILL at random moments resumes exactly or is refused with the time to use.
add_test(NAME restart_faults
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart_faults.sh ${OUT}/restart-faults)
set_tests_properties(restart_faults PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1"
                     LABELS integration TIMEOUT 900)
# Grains inserted and deleted mid-run on 1, 2, 4 ranks: never lost, never counted twice.
add_test(NAME cloud_churn COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cloud_churn.sh ${OUT}/cloud-churn)
set_tests_properties(cloud_churn PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 1200)

# Adaptive coupling: the settling sphere is caught at the water entry, within 1 % of the
# analytical velocity in fewer than half the fixed interval's CFD steps; the entry-lag guard
# speaks at every 300; adaptive consolidation meets issue 3's targets (adaptive_coupling.sh)
add_test(NAME adaptive_coupling COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/adaptive_coupling.sh ${OUT}/adaptive)
set_tests_properties(adaptive_coupling PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)

# A layered bed of frozen grains under seepage: every layer's drag is the closure's at its own
# porosity and flux, within 1 % at dt_DEM/tau_eff ~ 1e-3 and 0.1 % at ~ 1 (layered_bed.sh).
add_test(NAME layered_bed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layered_bed.sh ${OUT}/layered-bed)
set_tests_properties(layered_bed PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
# Grains crossing the faces of a fully periodic box keep their drag at every coupling step,
# whatever LIGGGHTS' neighbour schedule (periodic_box.sh).
add_test(NAME periodic_box COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/periodic_box.sh ${OUT}/periodic-box)
set_tests_properties(periodic_box PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
# Grains settling through a plane Couette flow: with interpolation cellPoint each follows the
# fluid's velocity at its own height (residual slip < 2 % of the cell values' staircase on a
# lattice, < 10 % on a graded mesh); with cell, the staircase's U' h / sqrt(12) (shear_settling.sh).
add_test(NAME shear_settling COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shear_settling.sh ${OUT}/shear-settling)
set_tests_properties(shear_settling PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
# Liquid-fluidised bed (cases/fluidised_bed --smoke, one cell wide): fluidised, the pressure
# drop carries the buoyant weight (1 %), the bed's porosity is the closure's steady bed's
# (1 %), the momentum balance with the distributor holds (1 %) (fluidised_bed.sh).
add_test(NAME fluidised_bed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fluidised_bed.sh ${OUT}/fluidised-bed)
set_tests_properties(fluidised_bed PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
# Sandpile ensemble driver (cases/sandpile/ensemble --smoke, dry and wet, two seeds, two at a
# time): every pile's checks (no grain lost, hopper empty, base force within 2 %, wet: the
# total base load within 2 %, the coarse-grained field's load at half height within 2 %),
# the table, and the resume of a stopped study (sandpile_ensemble.sh).
# The 3D sandpile (Allrun --3d --smoke): the checks of the slot's piles, the radial profile's
# share of the base force and the pile's centre on the axis (sandpile_3d.sh).
add_test(NAME sandpile_3d COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sandpile_3d.sh ${OUT}/sandpile-3d)
set_tests_properties(sandpile_3d PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
add_test(NAME sandpile_ensemble COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sandpile_ensemble.sh ${OUT}/sandpile-ensemble)
set_tests_properties(sandpile_ensemble PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
# Granular column collapse in a viscous fluid (cases/granular_collapse --smoke): the recipe
# gives the experiment's loose and dense volume fractions (0.02), no grain is lost, the dense
# column's base pore pressure is negative and below the loose one's, its run-out shorter
# (granular_collapse.sh).
add_test(NAME granular_collapse COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/granular_collapse.sh ${OUT}/granular-collapse)
set_tests_properties(granular_collapse PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
# Upward seepage through a packed column with periodic sides (cases/seepage_column --quick):
# pressure drop = drag on the grains to 1 %, flux against the closure at the cells' porosity
# to 4 %, base force = buoyant weight less drag to 2 % (seepage_check.py).
add_test(NAME seepage_column COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/seepage_column.sh ${OUT}/seepage-column)
set_tests_properties(seepage_column PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
# tools/new-case: its refusals (missing arguments, unknown --like, a folder not empty), and a
# column case written to a temporary folder, run there in its quick form and checked like
# seepage_column (new_case.sh).
add_test(NAME new_case COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/new_case.sh ${OUT}/new-case)
set_tests_properties(new_case PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
