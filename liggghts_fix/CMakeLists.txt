# The LIGGGHTS side: the fix styles couple/soil and nve/sphere/soil, and the in-process
# session that creates LIGGGHTS, registers the styles and drives it. Compiled with
# Debian's LIGGGHTS ABI defines (carried by the LIGGGHTS::liggghts imported target).
#
# An OBJECT library: its object files go into the program that links it (soilFoam) as they
# are, and a linker keeps every object file it is given. The session registers itself as
# the DEM engine "liggghts" from a static object (liggghts_session.cpp) that no other code
# names, so as a static archive member it would be dropped, and a shared library that no
# symbol is taken from may not even be loaded (--as-needed).
# The include folder is PRIVATE: the CFD side includes no header of this folder (it creates
# the engine through soilcfd::DemEngineRegistry).
add_library(soilcfd_liggghts OBJECT fix_couple_soil.cpp fix_nve_sphere_soil.cpp liggghts_session.cpp liggghts_screen.cpp grain_census.cpp)
add_library(soilcfd::liggghts_fix ALIAS soilcfd_liggghts)
target_include_directories(soilcfd_liggghts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soilcfd_liggghts PUBLIC soilcfd::adapter PRIVATE LIGGGHTS::liggghts)
target_compile_features(soilcfd_liggghts PUBLIC cxx_std_17)
