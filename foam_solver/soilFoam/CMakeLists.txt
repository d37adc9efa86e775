# soilFoam: the OpenFOAM application (OpenFOAM conventions inside, built by CMake with
# the OpenFOAM::OpenFOAM imported target that carries Debian's ABI defines).
add_executable(soilFoam soilFoam.C demCoupling.C demCouplingSetup.C demCouplingChecks.C couplingExchange.C fluidInterpolation.C couplingReport.C demRestartPoints.C caseChecks.C boundaryBalance.C meshChecks.C)
set_source_files_properties(soilFoam.C demCoupling.C demCouplingSetup.C demCouplingChecks.C couplingExchange.C fluidInterpolation.C couplingReport.C demRestartPoints.C caseChecks.C boundaryBalance.C meshChecks.C PROPERTIES LANGUAGE CXX)
target_include_directories(soilFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# soilcfd::liggghts_fix is an OBJECT library: its objects are linked in whole, so the DEM
# engine "liggghts" it registers is there although no code here names it (no header of
# liggghts_fix/ is included: the engine is created through soilcfd::DemEngineRegistry).
target_link_libraries(soilFoam PRIVATE OpenFOAM::OpenFOAM soilcfd::liggghts_fix soilcfd::adapter MPI::MPI_CXX)
target_compile_features(soilFoam PRIVATE cxx_std_17)
set_target_properties(soilFoam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
