# Debian's OpenFOAM v1912 (packages openfoam, libopenfoam) as IMPORTED targets. Debian
# ships the libraries but no headers; tools/bootstrap.sh unpacks them from Debian's source
# package into SOILCFD_FOAM_SRC. The interface carries the ABI of Debian's build
# (linux64Gcc, double precision, 32-bit labels, Opt).
set(SOILCFD_FOAM_SRC "$ENV{SOILCFD_FOAM_SRC}" CACHE PATH "OpenFOAM source tree with lnInclude dirs")
if(NOT SOILCFD_FOAM_SRC)
  set(SOILCFD_FOAM_SRC /opt/soilcfd/openfoam-1912-src CACHE PATH "" FORCE)
endif()
find_path(OpenFOAM_INCLUDE_DIR fvCFD.H PATHS ${SOILCFD_FOAM_SRC}/src/finiteVolume/lnInclude NO_DEFAULT_PATH)
find_library(OpenFOAM_CORE_LIBRARY OpenFOAM PATHS /usr/lib NO_DEFAULT_PATH)
find_library(OpenFOAM_FV_LIBRARY finiteVolume PATHS /usr/lib NO_DEFAULT_PATH)
find_library(OpenFOAM_MESHTOOLS_LIBRARY meshTools PATHS /usr/lib NO_DEFAULT_PATH)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenFOAM
  REQUIRED_VARS OpenFOAM_INCLUDE_DIR OpenFOAM_CORE_LIBRARY OpenFOAM_FV_LIBRARY OpenFOAM_MESHTOOLS_LIBRARY
  FAIL_MESSAGE "OpenFOAM v1912 headers or libraries not found: run tools/bootstrap.sh")
if(OpenFOAM_FOUND AND NOT TARGET OpenFOAM::finiteVolume)
  add_library(OpenFOAM::OpenFOAM INTERFACE IMPORTED)
  set_target_properties(OpenFOAM::OpenFOAM PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES
      "${SOILCFD_FOAM_SRC}/src/OpenFOAM/lnInclude;${SOILCFD_FOAM_SRC}/src/OSspecific/POSIX/lnInclude;${SOILCFD_FOAM_SRC}/src/finiteVolume/lnInclude;${SOILCFD_FOAM_SRC}/src/meshTools/lnInclude"
    INTERFACE_COMPILE_DEFINITIONS "OPENFOAM=1912;WM_DP;WM_LABEL_SIZE=32;NoRepository"
    INTERFACE_COMPILE_OPTIONS "-m64;-pthread;-ftemplate-depth-100;-Wno-old-style-cast;-Wno-unused-parameter"
    INTERFACE_LINK_OPTIONS "LINKER:--add-needed;LINKER:--no-as-needed"
    INTERFACE_LINK_LIBRARIES "${OpenFOAM_FV_LIBRARY};${OpenFOAM_MESHTOOLS_LIBRARY};${OpenFOAM_CORE_LIBRARY};dl;m")
  add_library(OpenFOAM::finiteVolume ALIAS OpenFOAM::OpenFOAM)
endif()
