/* ----------------------------------------------------------------------
   soilcfd - LIGGGHTS/OpenFOAM coupling for soils

   fix ID all couple/soil keyword value ...

   Couples the particles to the fluid solved by soilFoam. At every DEM step it
   re-evaluates the drag of each particle from its current velocity and the fluid
   state (velocity, porosity, pressure gradient) frozen over the sub-cycle, adds
   drag and buoyancy to the particle force, and sums the drag so the fluid gets
   the interval average. Keywords and defaults: README.md, "The fix".
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(couple/soil,FixCoupleSoil)

#else

#ifndef LMP_FIX_COUPLE_SOIL_H
#define LMP_FIX_COUPLE_SOIL_H

#include <cmath>
#include <memory>
#include <string>

#include "fix.h"
#include "soilcfd/drag.hpp"
#include "soilcfd/formulation.hpp"

namespace LAMMPS_NS {

class FixCoupleSoil : public Fix {
 public:
  FixCoupleSoil(class LAMMPS *, int, char **);
  ~FixCoupleSoil();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);

  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();
  double memory_usage();

  // --- accessed by the coupling session (liggghts_session.cpp) ---
  void set_fluid_properties(double rho, double mu) { rho_fluid = rho; mu_fluid = mu; }
  void reset_accumulators();
  int every() const { return every_; }
  soilcfd::Formulation model() const { return model_; }
  bool implicit_drag() const { return implicit_; }
  double gravity_magnitude() const {
    return sqrt(gravity[0] * gravity[0] + gravity[1] * gravity[1] + gravity[2] * gravity[2]);
  }
  const std::string &command() const { return command_; }
  double *fluid_data() { return fluid ? fluid[0] : nullptr; }
  const double *drag_data() const { return dragsum ? dragsum[0] : nullptr; }
  int steps_accumulated() const { return nsteps; }

 private:
  void apply(bool accumulate);
  void check_in_box(int i);
  void warn_explicit(int i, double beta, double n);
  double slip_window(double d, double n, double slip, double beta) const;
  [[noreturn]] void fail(const std::string &msg);

  int every_;                         // DEM steps per CFD step
  soilcfd::Formulation model_;        // A or B (formulation.hpp)
  std::unique_ptr<soilcfd::DragLaw> drag_;
  std::string drag_name;
  bool buoyancy_;                     // add -rho_f V g (and -V grad p' in model A)
  bool implicit_;                     // backward-Euler half-kick factor on the drag
  bool continuity_;                   // fluid velocity answers the particle's change (apply())
  bool warned_explicit;               // warn_explicit() said it already
  double slip_tol;                    // drag law re-evaluated once beta would change by this (slip_window())
  std::string command_;

  double rho_fluid, mu_fluid;         // set by soilFoam from transportProperties
  double gravity[3];
  double **fluid;                     // per atom: soilcfd::FluidRecord
  double **dragsum;                   // per atom: soilcfd::DragRecord, summed over steps
  double **fluidforce;                // per atom: drag + buoyancy of the last step (f_ID[1..3])
  int nsteps;
  bool have_last;                     // fluidforce holds a last step's force (run or restart)
};

}  // namespace LAMMPS_NS

#endif
#endif
