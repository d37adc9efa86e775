# soilcfd: LIGGGHTS (DEM) + OpenFOAM (CFD) coupling for soils.
#   adapter/       plain C++17 library, no host headers (the build enforces it)
#   liggghts_fix/  the LIGGGHTS fix `couple/soil` and the in-process DEM session
#   foam_solver/   the OpenFOAM application soilFoam
#   tests/         GoogleTest unit tests and coupled integration tests (CTest)
#   bench/costs/   the adapter's cost per particle, without the hosts
cmake_minimum_required(VERSION 3.18)
project(soilcfd VERSION 0.1 LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not supported: use cmake -S . -B build")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
# Messages that name their source file (OpenFOAM's FatalError, LIGGGHTS' error->all) give
# it relative to the project, not as the path of the machine that compiled it.
add_compile_options(-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=)

option(SOILCFD_WITH_HOSTS "Build the LIGGGHTS fix and the OpenFOAM solver" ON)
include(CTest)

find_package(MPI REQUIRED COMPONENTS CXX)

add_subdirectory(adapter)
if(SOILCFD_WITH_HOSTS)
  find_package(LIGGGHTS REQUIRED)
  find_package(OpenFOAM REQUIRED)
  add_subdirectory(liggghts_fix)
  add_subdirectory(foam_solver)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(bench/costs)
endif()
