# Environment for Debian's OpenFOAM v1912 programs (source it). Debian's etc/bashrc calls a
# missing bin/foamEtcFile, so the few variables the programs need are set here.
# Nothing about MPI: the project's scripts start mpirun through mpi_run (case-functions.sh),
# which allows root and keeps Open MPI's TCP on loopback for that command alone.
export WM_PROJECT=OpenFOAM
export WM_PROJECT_VERSION=v1912
export WM_PROJECT_DIR=/usr/share/openfoam
export FOAM_MPI=openmpi-system
