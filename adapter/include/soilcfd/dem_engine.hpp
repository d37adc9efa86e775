#pragma once
// What the CFD side needs from the DEM, without a LIGGGHTS header: the coupled fix in
// liggghts_fix/ implements it. Particle arrays are the DEM's own memory (zero copy), valid
// between two calls of run(). An engine is started through DemEngineRegistry (below) from
// a DemLaunch, so the CFD side names the engine and includes no header of it.
#include <mpi.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "soilcfd/formulation.hpp"
#include "soilcfd/registry.hpp"
#include "soilcfd/vec3.hpp"

namespace soilcfd {

// Per particle, the fluid state frozen over a sub-cycle, written by the CFD side.
// Layout of one record of FluidRecord::size doubles.
struct FluidRecord {
  enum : int { Ux, Uy, Uz, Porosity, GradPx, GradPy, GradPz, CellRank, Cell, size };
  // CellRank and Cell hold rank+1 and cell+1 of the cell holding the centre; 0 = not in fluid.
};

// Per particle, the fix's record for the sub-cycle: 24 doubles, three cache lines (the fix
// aligns each row to 64 bytes), laid out by how a DEM step touches them. Line 0 is written at
// every step: the last step's fluid force (drag + buoyancy: its drag is ForceX - Bx) and the
// sums the adapter reads (the drag the particle felt and beta, summed over the sub-cycle's
// DEM steps). Line 1 and the first three of line 2 are read at every step, set from the fluid
// state once per sub-cycle: the fluid velocity less the continuity correction's offset W and
// its gain, u* - v = W - Gain v (Gain = 0: not in the fluid); the buoyancy force; beta and
// the implicit lag factor of the drag law's last evaluation, and its slip window as squared
// bounds (a step needs no square root unless the law is evaluated again). The rest is read
// only when the law is evaluated or the fluid state is new: the slip at the centre of the last
// evaluation's window (slip_tol), the way the slip last left a window (+1 up, -1 down, 0 not
// yet; grain_drag.cpp) and the mean drag of the sub-cycle before (how fast the exchanged
// force changes: coupling_rates.hpp). Beta is the closure's coefficient (the law's times the
// formulation's factor) whatever the integration. grain_drag.hpp.
struct DragRecord {
  enum : int { ForceX, ForceY, ForceZ, Fx, Fy, Fz, Beta, Spare,
               Gain, Wx, Wy, Wz, Bx, By, Bz, CacheLag,
               CacheBeta, CacheSlip2Low, CacheSlip2High, CacheSlip, CacheTrend, LastFx, LastFy, LastFz, size };
};

struct LocalParticles {
  int count = 0;
  const double* x = nullptr;       // 3 per particle [m]
  const double* v = nullptr;       // 3 per particle [m/s]
  const double* radius = nullptr;  // 1 per particle [m]
  const double* mass = nullptr;    // 1 per particle [kg]
  const int* id = nullptr;         // 1 per particle: the DEM's id (for messages)
  const double* drag = nullptr;    // DragRecord::size per particle
  double* fluid = nullptr;         // FluidRecord::size per particle
  int stepsAccumulated = 0;        // DEM steps summed into `drag`
};

struct StepDragStats {
  long long grainSteps = 0;   // particle-steps coupled to the fluid
  long long evaluations = 0;  // drag law evaluations among them (the rest reuse beta: slip_tol)
  double seconds = 0.0;       // wall time of the fix's per-step loop
  bool withHalfKick = false;  // that loop also did the integrator's second half-kick
                              // (nve/sphere/soil), which LIGGGHTS' own would do apart
};

class DemEngine {
 public:
  virtual ~DemEngine() = default;
  virtual double timestep() const = 0;          // dt_DEM [s]
  virtual int stepsPerCoupling() const = 0;     // the fix's `every`
  virtual Formulation formulation() const = 0;  // the fix's `model`
  virtual std::string fixCommand() const = 0;   // for messages: "fix cfd all couple/soil ..."
  virtual bool implicitDrag() const = 0;        // the fix's `implicit`
  virtual double gravity() const = 0;           // |g| of the script's fix gravity [m/s^2], 0 if none
  // g of the script's fix gravity [m/s^2] (zeros if none), once LIGGGHTS is set up (prepare)
  virtual Vec3 gravityVector() const { return {}; }
  // Fluid properties the per-step drag needs; set once by the CFD side.
  virtual void setFluidProperties(double rhoFluid, double mu) = 0;
  // Sets the DEM up for the coupled runs without advancing it; once, before the first
  // exchange (which must come after it).
  virtual void prepare() = 0;
  // Advances the DEM by `steps` steps (resets the drag accumulators first); throws RunError
  // if grains were lost on the way.
  virtual void run(int steps) = 0;
  virtual LocalParticles particles() = 0;
  // Number of coupled particles over all ranks.
  virtual long long globalCount() const = 0;
  // The DEM's simulation box [m]: lower and upper corners.
  virtual void box(double lo[3], double hi[3]) const = 0;
  // DEM time [s] and step count (a restarted DEM continues its own).
  virtual double time() const = 0;
  virtual long long step() const = 0;
  // Writes the DEM state (particles, contact history, walls) to `file`, one file written
  // by rank 0. Collective. The caller passes a temporary name and checks and renames the
  // file itself (restart_manifest.hpp): the engine need not report a short write.
  virtual void writeRestart(const std::string& file) = 0;
  // What the fix's drag at every DEM step has cost on this rank so far (part of the
  // DEM's time): zeros if the engine does not measure it.
  virtual StepDragStats stepDragStats() const { return {}; }
};

// How the CFD side asks for the DEM to be started (couplingProperties: demScript, demLog,
// quietDem, demPreRun, demVariables; the restart point), whatever the engine.
struct DemLaunch {
  std::string script;                                          // the DEM's input script
  std::string logFile = "log.liggghts";                        // the DEM's log file
  std::vector<std::pair<std::string, std::string>> variables;  // script variables: name, value
  bool quietRuns = true;     // DEM screen output of the coupled runs goes to the log only
  bool allowPreRun = false;  // the script may run the DEM before the coupling (demPreRun)
  // A resumed run: the script reads the DEM state from `restartFile` (the engine tells the
  // script, e.g. LIGGGHTS' variables restarted and restart_file)
  bool resumed = false;
  std::string restartFile;
};

// The DEM engines by name, each started on `comm` from a launch description. An engine
// registers itself where it is built, e.g. liggghts_fix/liggghts_session.cpp:
//   const FactoryRegistrar<DemEngineRegistry> r("liggghts", "...", &startLiggghts);
// and is created with DemEngineRegistry::instance().create("liggghts", where, comm, launch).
using DemEngineRegistry = Registry<std::unique_ptr<DemEngine>, MPI_Comm, const DemLaunch&>;
extern template class Registry<std::unique_ptr<DemEngine>, MPI_Comm, const DemLaunch&>;  // registries.cpp

}  // namespace soilcfd
