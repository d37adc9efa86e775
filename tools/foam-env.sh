# Environment for Debian's OpenFOAM v1912 programs (source it). Debian's etc/bashrc calls a
# missing bin/foamEtcFile, so the few variables the programs need are set here.
export WM_PROJECT=OpenFOAM
export WM_PROJECT_VERSION=v1912
export WM_PROJECT_DIR=/usr/share/openfoam
export FOAM_MPI=openmpi-system
# mpirun as root (CI, containers) needs explicit permission; harmless otherwise.
export OMPI_ALLOW_RUN_AS_ROOT=1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
