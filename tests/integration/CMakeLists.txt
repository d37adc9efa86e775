# Coupled integration tests: real Debian LIGGGHTS, OpenFOAM and Open MPI, started as a
# user starts them (through the case's Allrun or soilFoam itself).
set(OUT ${CMAKE_BINARY_DIR}/test-runs)

add_test(NAME settling_smoke_serial
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/settling_smoke.sh ${OUT}/settling-serial 1)
add_test(NAME settling_smoke_parallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/settling_smoke.sh ${OUT}/settling-np2 2 ${OUT}/settling-serial)
add_test(NAME bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh ${OUT}/bad-input)

set_tests_properties(settling_smoke_parallel PROPERTIES DEPENDS settling_smoke_serial)
set_tests_properties(settling_smoke_serial settling_smoke_parallel bad_input
                     PROPERTIES ENVIRONMENT "SOILCFD_SKIP_BUILD=1" LABELS integration TIMEOUT 600)
