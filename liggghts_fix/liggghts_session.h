/* ----------------------------------------------------------------------
   soilcfd - the in-process LIGGGHTS session seen from the CFD side.

   No LIGGGHTS header here: soilFoam includes this file and talks to the DEM
   only through soilcfd::DemEngine.
------------------------------------------------------------------------- */

#ifndef SOILCFD_LIGGGHTS_SESSION_H
#define SOILCFD_LIGGGHTS_SESSION_H

#include <mpi.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "soilcfd/dem_engine.hpp"

namespace soilcfd {

struct LiggghtsOptions {
  std::string script;                                    // LIGGGHTS input script
  std::string logFile = "log.liggghts";
  std::vector<std::pair<std::string, std::string>> variables;  // -var name value
  bool quietRuns = true;  // DEM screen output of the coupled runs goes to the log only
  bool allowPreRun = false;  // the script may run the DEM before the coupling (demPreRun)
};

// Creates LIGGGHTS on `comm`, registers the fix style couple/soil, runs the script and
// finds the one couple/soil fix in it. Throws ConfigError (naming the script) if the
// script is missing, has no such fix, runs the DEM itself (unless allowPreRun), integrates
// no motion, or has no grains and inserts none. Each run() then checks that no grain was
// lost (RunError).
std::unique_ptr<DemEngine> startLiggghts(MPI_Comm comm, const LiggghtsOptions& options);

}  // namespace soilcfd

#endif
