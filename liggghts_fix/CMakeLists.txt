# The LIGGGHTS side: the fix style couple/soil and the in-process session that creates
# LIGGGHTS, registers the style and drives it. Compiled with Debian's LIGGGHTS ABI defines
# (carried by the LIGGGHTS::liggghts imported target).
add_library(soilcfd_liggghts SHARED fix_couple_soil.cpp liggghts_session.cpp liggghts_screen.cpp grain_census.cpp)
add_library(soilcfd::liggghts_fix ALIAS soilcfd_liggghts)
target_include_directories(soilcfd_liggghts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soilcfd_liggghts PUBLIC soilcfd::adapter PRIVATE LIGGGHTS::liggghts)
target_compile_features(soilcfd_liggghts PUBLIC cxx_std_17)
