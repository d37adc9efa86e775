# Debian's LIGGGHTS 3.8 (packages liggghts, libliggghts-dev) as an IMPORTED target whose
# interface carries the ABI of Debian's build: the default LAMMPS_SMALLBIG sizes. A fix
# compiled with other sizes would silently corrupt the layout of Fix and Atom.
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATH_SUFFIXES liggghts)
find_library(LIGGGHTS_LIBRARY liggghts)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LIGGGHTS REQUIRED_VARS LIGGGHTS_LIBRARY LIGGGHTS_INCLUDE_DIR)
if(LIGGGHTS_FOUND AND NOT TARGET LIGGGHTS::liggghts)
  add_library(LIGGGHTS::liggghts UNKNOWN IMPORTED)
  set_target_properties(LIGGGHTS::liggghts PROPERTIES
    IMPORTED_LOCATION "${LIGGGHTS_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LIGGGHTS_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "LAMMPS_SMALLBIG")
  target_link_libraries(LIGGGHTS::liggghts INTERFACE MPI::MPI_CXX)
endif()
