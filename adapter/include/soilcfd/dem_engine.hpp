#pragma once
// What the CFD side needs from the DEM, without a LIGGGHTS header: the coupled fix in
// liggghts_fix/ implements it. Particle arrays are the DEM's own memory (zero copy), valid
// between two calls of run().
#include <string>
#include <vector>

#include "soilcfd/formulation.hpp"

namespace soilcfd {

// Per particle, the fluid state frozen over a sub-cycle, written by the CFD side.
// Layout of one record of FluidRecord::size doubles.
struct FluidRecord {
  enum : int { Ux, Uy, Uz, Porosity, GradPx, GradPy, GradPz, CellRank, Cell, size };
  // CellRank and Cell hold rank+1 and cell+1 of the cell holding the centre; 0 = not in fluid.
};

// Per particle, what the fix accumulated over the sub-cycle: the sum over DEM steps of
// the drag force it applied and of the drag coefficient beta; the mean drag of the
// sub-cycle before (how fast the exchanged force changes: coupling_rates.hpp); and the
// particle's velocity at the start of the sub-cycle (the fix's continuity correction);
// the slip, drag coefficient and slip window of the drag law's last evaluation (the fix's
// slip_tol).
struct DragRecord {
  enum : int { Fx, Fy, Fz, Beta, LastFx, LastFy, LastFz, StartVx, StartVy, StartVz, CacheSlip, CacheBeta,
               CacheWindow, size };
};

struct LocalParticles {
  int count = 0;
  const double* x = nullptr;       // 3 per particle [m]
  const double* v = nullptr;       // 3 per particle [m/s]
  const double* radius = nullptr;  // 1 per particle [m]
  const double* mass = nullptr;    // 1 per particle [kg]
  const double* drag = nullptr;    // DragRecord::size per particle
  double* fluid = nullptr;         // FluidRecord::size per particle
  int stepsAccumulated = 0;        // DEM steps summed into `drag`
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
  // Fluid properties the per-step drag needs; set once by the CFD side.
  virtual void setFluidProperties(double rhoFluid, double mu) = 0;
  // Sets the DEM up for the coupled runs without advancing it; once, before the first
  // exchange (which must come after it).
  virtual void prepare() = 0;
  // Advances the DEM by `steps` steps (resets the drag accumulators first).
  virtual void run(int steps) = 0;
  virtual LocalParticles particles() = 0;
  // Number of coupled particles over all ranks.
  virtual long long globalCount() const = 0;
  // DEM time [s] and step count (a restarted DEM continues its own).
  virtual double time() const = 0;
  virtual long long step() const = 0;
  // Writes the DEM state (particles, contact history, walls) to `file`. Collective.
  virtual void writeRestart(const std::string& file) = 0;
};

}  // namespace soilcfd
