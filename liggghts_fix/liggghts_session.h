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
};

// Creates LIGGGHTS on `comm`, registers the fix style couple/soil, runs the script and
// finds the one couple/soil fix in it. Throws ConfigError (naming the script) if the
// script is missing or has no such fix.
std::unique_ptr<DemEngine> startLiggghts(MPI_Comm comm, const LiggghtsOptions& options);

}  // namespace soilcfd

#endif
