#pragma once
// How fast the coupled state changes, measured at every coupling step: the numbers the
// adaptive interval (interval_controller.hpp) and the run-time guards (stability_guards.hpp)
// decide from. All are maxima (or minima) over every rank, from one reduction of a few
// numbers per step.
//
//   particle Courant   max |v_p| dt_c / h            cells a particle crossed (fluid record lags)
//   entry time         min time for a particle outside the fluid to reach the mesh box
//   tau_eff            min m_p / beta_p, beta with the local porosity (particle response time)
//   force change       max (1-n) |F_n - F_n-1| / W'  mean fluid force change per step, in
//                                                    buoyant weights W' = m g |1 - rho_f/rho_p|,
//                                                    times the solid fraction of the cell
//   entry lag          max time a particle that entered the fluid during the step went
//                      unseen (its depth inside the mesh box / speed)
//   fluid Courant      max |U| dt_c / h              (set by the CFD side)
//   porosity change    max |n_n - n_n-1| over cells  (set by the CFD side; drives dn/dt)
//   pressure change    max |p_n - p_n-1| / max(max |p_n|, peak / 10, rho_f g h)  (set by the
//                      CFD side: the time step of the fluid's own pore-pressure diffusion;
//                      peak = the largest max |p| of the run so far)
#include <mpi.h>

#include <limits>

#include "soilcfd/dem_engine.hpp"
#include "soilcfd/locate.hpp"

namespace soilcfd {

struct CouplingRates {
  static constexpr double none = std::numeric_limits<double>::infinity();
  double interval = 0.0;         // the coupling interval these were measured over [s]
  double particleCourant = 0.0;
  double entryTime = none;       // [s]
  double tauEff = none;          // [s]
  double forceChange = 0.0;      // buoyant weights per coupling step
  double fluidCourant = 0.0;
  double porosityChange = 0.0;
  double porosityFlicker = 0.0;  // a cell's porosity in a limit cycle: its jump (0: none) and centre [m]
  Vec3 flickerAt;
  double pressureChange = 0.0;
  double pressureFloor = 0.0;    // the part of it a shorter interval would not remove (change_floor.hpp)
  double entryLag = 0.0;         // [s]
  double kineticEnergy = 0.0;    // of all particles [J] (the stress suite's energy check)
};

// What the particles tell, over all ranks. `meshBox` is the whole fluid mesh's box, `h`
// its smallest cell size, `gravity` |g|; `interval` the sub-cycle just run.
struct ParticleRateInputs {
  Box meshBox;
  double h = 0.0;
  double gravity = 9.81;
  double rhoFluid = 1000.0;
  double interval = 0.0;
};

CouplingRates measureParticleRates(const LocalParticles& local, const ParticleRateInputs& in, MPI_Comm comm);

// Time for a point at x moving at v, accelerated at most by |g| toward the box, to reach
// it; infinity if it moves away or is inside.
double timeToReach(const Box& box, Vec3 x, Vec3 v, double gravity);
// Distance from x inside the box to its nearest face (0 outside).
double depthInside(const Box& box, Vec3 x);

}  // namespace soilcfd
