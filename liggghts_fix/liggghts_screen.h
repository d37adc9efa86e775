/* ----------------------------------------------------------------------
   soilcfd - LIGGGHTS' screen in the coupled session.

   LIGGGHTS prints its errors to its screen only (error->one) or to the screen
   and its log (error->all), and then stops the process. During soilFoam's
   quiet runs the screen is not the terminal, and when stdout is piped its
   buffer is lost at MPI_Abort. This screen passes LIGGGHTS' output on to
   stdout (rank 0, outside quiet runs) and sends every error line to stderr at
   once, after flushing stdout, under one line saying what LIGGGHTS was doing
   and the command it was executing (and to stdout too when that is another
   file, so that a log of stdout has it).
------------------------------------------------------------------------- */

#ifndef SOILCFD_LIGGGHTS_SCREEN_H
#define SOILCFD_LIGGGHTS_SCREEN_H

#include <cstdio>
#include <string>

namespace soilcfd {

// The stream to set as LAMMPS::screen on every rank (one per process). `forward`: whether
// its ordinary output goes on to stdout (LIGGGHTS gives rank 0 a screen, the others none).
FILE *openLiggghtsScreen(bool forward);

// Ordinary output on to stdout or not (quiet runs); error lines reach stderr either way.
void forwardLiggghtsScreen(bool forward);

// What LIGGGHTS is doing, for the line above an error: "reading ../DEM/in.case", ...
void setLiggghtsActivity(const std::string &activity);

// The command LIGGGHTS is executing (named above an error too); nullptr: none
void setLiggghtsCommandSource(std::string (*command)());

}  // namespace soilcfd

#endif
