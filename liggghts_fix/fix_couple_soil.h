/* ----------------------------------------------------------------------
   soilcfd - LIGGGHTS/OpenFOAM coupling for soils

   fix ID all couple/soil keyword value ...

   Couples the particles to the fluid solved by soilFoam. At every DEM step it
   re-evaluates the drag of each particle from its current velocity and the fluid
   state (velocity, porosity, pressure gradient) frozen over the sub-cycle, adds
   drag and buoyancy to the particle force, and sums the drag so the fluid gets
   the interval average. What does not change within the sub-cycle is worked out
   once at its start (begin_subcycle), so a DEM step costs a few multiplications
   and three cache lines per grain. Keywords and defaults:
   docs/user/fix_couple_soil.md.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(couple/soil,FixCoupleSoil)

#else

#ifndef LMP_FIX_COUPLE_SOIL_H
#define LMP_FIX_COUPLE_SOIL_H

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fix.h"
#include "soilcfd/formulation.hpp"
#include "soilcfd/grain_drag.hpp"

namespace LAMMPS_NS {

// error->all with `msg`, which also goes to stderr (rank 0) where LIGGGHTS' screen is not
// the terminal, as in soilFoam's quiet runs: how the coupling's fixes stop a run
void error_all_shown(LAMMPS *lmp, const char *file, int line, const std::string &msg);

class FixCoupleSoil : public Fix {
 public:
  FixCoupleSoil(class LAMMPS *, int, char **);
  ~FixCoupleSoil();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  void pre_exchange();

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
  void set_fluid_properties(double rho, double mu) { drag_->setFluid(rho, mu); }
  void begin_subcycle();
  long long drag_law_evaluations() const { return evaluations; }
  long long grain_steps() const { return grainsteps; }
  double step_seconds() const { return stepseconds; }
  bool folds_integration() const { return kicked; }  // nve/sphere/soil integrated grains here
  int every() const { return every_; }
  soilcfd::Formulation model() const { return drag_->options().model; }
  bool implicit_drag() const { return drag_->options().implicit; }
  double gravity_magnitude() const { return drag_->gravityMagnitude(); }  // as of the last sub-cycle
  const std::string &command() const { return command_; }
  double *fluid_data() { return fluid ? fluid[0] : nullptr; }
  const double *drag_data() const { return record ? record[0] : nullptr; }
  int steps_accumulated() const { return nsteps; }

  // --- called by nve/sphere/soil (fix_nve_sphere_soil.h) ---
  // nve/sphere's second half-kick: dtf / (mass * massFactor) for the velocity,
  // dtfRotate / (radius^2 * mass) for the spin.
  struct Kick { double dtf, massFactor, dtfRotate; };
  // The drag and buoyancy of the grains in `groupbit`, added to their force, and the
  // half-kick with that force: one pass instead of post_force's and nve/sphere's.
  void drag_and_kick(int groupbit, const Kick &kick);

 private:
  // The drag of each grain that `select(i)` takes, added to its force; then `finish(i)`.
  // Returns how many grains it took.
  template <bool Accumulate, class Select, class Finish> int apply(Select &&select, Finish &&finish);
  void check_in_box();
  soilcfd::Grain grain(int i) const;
  void left_box(int i, int axis);
  void collect_group_conflicts(int self);  // self: this fix's index among the fixes
  void check_group_conflicts();            // fails if some grain, on any rank, is in one
  void warn_explicit(int i);
  void warn_beyond_law(int i);
  [[noreturn]] void fail(const std::string &msg);

  int every_;                         // DEM steps per CFD step
  std::unique_ptr<soilcfd::GrainDrag> drag_;  // the per-grain physics (adapter, grain_drag.hpp)
  bool warned_explicit;               // warn_explicit() said it already
  bool warned_law;                    // warn_beyond_law() said it already
  std::string drag_name;              // the keyword's value, for messages
  class FixGravity *gravity_fix;      // the script's fix gravity (init), NULL if none
  int folded_groupbits;               // groups whose drag nve/sphere/soil adds (init), 0 if none
  struct GroupConflict { int bitsA, bitsB; std::string message; };
  std::vector<GroupConflict> conflicts;  // a grain in groups A and B is refused (init)
  std::string command_;

  double **fluid;                     // per atom: soilcfd::FluidRecord (written by the adapter)
  double **record;                    // per atom: soilcfd::DragRecord (sums, sub-cycle constants),
                                      // rows in one block aligned to a cache line (grow_arrays)
  int record_rows;                    // rows the block holds
  double **forcerows;                 // per atom: &record[i][ForceX], drag + buoyancy of the last
                                      // step, the fix's per-atom output f_ID[1..3]
  int nsteps;
  long long evaluations, grainsteps;  // drag law evaluations against grain-steps (slip_tol)
  double stepseconds;                 // wall time of post_force and drag_and_kick: the per-step
                                      // drag's cost (with nve/sphere/soil, its half-kick's too)
  bool have_last;                     // the record holds a last step's force (run or restart)
  bool kicked;                        // drag_and_kick integrated grains on this rank
};

}  // namespace LAMMPS_NS

#endif
#endif
