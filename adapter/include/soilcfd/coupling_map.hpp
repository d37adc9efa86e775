#pragma once
// The exchange at each coupling step, between particles (DEM) and cells (CFD).
//
// DEM -> CFD (mapParticles): locate each particle, share its volume among cells
// (void-fraction model) and give the cells minus the particle's interval-averaged drag and
// its drag coefficient with the same shares, so that
//   sum_cells particleVolume = sum_p V_p            (particles in the fluid)
//   sum_cells force          = sum_p mean drag_p    (momentum is conserved)
// CFD -> DEM (sampleFluid): the fluid velocity, porosity and pressure gradient of the cell
// holding each particle's centre, frozen for the next sub-cycle.
//
// Parallel exchange, simple form: every rank sees every particle (allgather) and sends
// back what its cells hold. Cost O(N_global) per rank; issue #5 replaces it with
// point-to-point exchange between overlapping ranks. On one rank nothing is communicated.
#include <mpi.h>

#include <vector>

#include "soilcfd/dem_engine.hpp"
#include "soilcfd/locate.hpp"
#include "soilcfd/timers.hpp"
#include "soilcfd/void_fraction.hpp"

namespace soilcfd {

// Per-cell results of mapParticles, sized by the local cell count.
struct CellExchange {
  std::vector<double> particleVolume;  // [m^3]
  std::vector<Vec3> force;             // sum of shares x mean drag on particles [N]
  std::vector<double> beta;            // sum of shares x mean beta [kg/s]
  void reset(int nCells);
};

// Cell fields the CFD side hands back, as contiguous arrays of the local cells.
struct FluidFields {
  const double* U = nullptr;         // 3 per cell, interstitial velocity [m/s]
  const double* porosity = nullptr;  // 1 per cell
  const double* gradP = nullptr;     // 3 per cell [Pa/m], may be null (model B)
};

class CouplingMap {
 public:
  CouplingMap(const CellLocator& locator, const VoidFractionModel& model, MPI_Comm comm);

  void mapParticles(const LocalParticles& local, CellExchange& cells, Timers& timers);
  void sampleFluid(const FluidFields& fields, LocalParticles& local, Timers& timers);

  long long particlesInFluid() const { return inFluid_; }

 private:
  const CellLocator& locator_;
  const VoidFractionModel& model_;
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  // The particles as this rank sees them in the current step (all of them in parallel).
  int total_ = 0, localOffset_ = 0;
  std::vector<double> gathered_;    // Record::size per particle seen here
  std::vector<double> sendBuffer_;  // this rank's records (parallel), fluid states coming back
  std::vector<double> norm_;
  std::vector<int> counts_, displs_;
  std::vector<int> centreCell_;   // this rank's cell of each seen particle, or -1
  std::vector<CellShare> shares_;
  std::vector<int> shareStart_;
  long long inFluid_ = 0;
};

}  // namespace soilcfd
