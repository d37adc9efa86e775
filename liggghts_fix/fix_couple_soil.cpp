/* ----------------------------------------------------------------------
   soilcfd - LIGGGHTS/OpenFOAM coupling for soils: fix couple/soil
------------------------------------------------------------------------- */

#include "fix_couple_soil.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_gravity.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "soilcfd/buoyancy.hpp"
#include "soilcfd/dem_engine.hpp"
#include "soilcfd/errors.hpp"

using namespace LAMMPS_NS;
using soilcfd::DragRecord;
using soilcfd::FluidRecord;

namespace {

const char *const kUsage =
    "allowed keywords: every N (DEM steps per CFD step, integer >= 1, default 100), "
    "model A|B (default B), drag NAME (default difelice), buoyancy yes|no (default yes), "
    "implicit yes|no (default yes), continuity yes|no (default yes), slip_tol X (default 1e-3)";

bool parse_yes_no(const char *value, bool &out) {
  if (strcmp(value, "yes") == 0) { out = true; return true; }
  if (strcmp(value, "no") == 0) { out = false; return true; }
  return false;
}

}  // namespace

/* ---------------------------------------------------------------------- */

FixCoupleSoil::FixCoupleSoil(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg),
  every_(100), model_(soilcfd::Formulation::B), drag_name("difelice"),
  buoyancy_(true), implicit_(true), continuity_(true), warned_explicit(false), slip_tol(1e-3), rho_fluid(0.0), mu_fluid(0.0),
  fluid(NULL), dragsum(NULL), fluidforce(NULL), nsteps(0), have_last(false)
{
  gravity[0] = gravity[1] = gravity[2] = 0.0;
  for (int i = 0; i < narg; i++) { command_ += (i ? " " : ""); command_ += arg[i]; }
  command_ = "fix " + command_;

  if (igroup != 0)
    fail("group must be 'all': every particle occupies pore volume and feels the fluid");

  for (int iarg = 3; iarg < narg; iarg += 2) {
    const char *key = arg[iarg];
    if (iarg + 1 >= narg)
      fail(std::string("keyword '") + key + "' needs a value; " + kUsage);
    const char *value = arg[iarg + 1];
    if (strcmp(key, "every") == 0) {
      char *end = NULL;
      long n = strtol(value, &end, 10);
      if (*end != '\0' || n < 1 || n > 1000000)
        fail(std::string("every '") + value + "': expected an integer >= 1 (DEM steps per CFD step)");
      every_ = static_cast<int>(n);
    } else if (strcmp(key, "model") == 0) {
      try { model_ = soilcfd::parseFormulation(value, command_ + ": model"); }
      catch (const soilcfd::ConfigError &e) { fail(e.what()); }
    } else if (strcmp(key, "drag") == 0) {
      drag_name = value;
    } else if (strcmp(key, "buoyancy") == 0) {
      if (!parse_yes_no(value, buoyancy_))
        fail(std::string("buoyancy '") + value + "': allowed: yes, no");
    } else if (strcmp(key, "slip_tol") == 0) {
      char *end = NULL;
      slip_tol = strtod(value, &end);
      if (*end != '\0' || !(slip_tol >= 0.0 && slip_tol < 0.1))
        fail(std::string("slip_tol '") + value + "': expected a number in [0, 0.1) (relative slip change; 0 = every step)");
    } else if (strcmp(key, "continuity") == 0) {
      if (!parse_yes_no(value, continuity_))
        fail(std::string("continuity '") + value + "': allowed: yes, no");
    } else if (strcmp(key, "implicit") == 0) {
      if (!parse_yes_no(value, implicit_))
        fail(std::string("implicit '") + value + "': allowed: yes, no");
    } else {
      fail(std::string("unknown keyword '") + key + "'; " + kUsage);
    }
  }
  try { drag_ = soilcfd::DragRegistry::instance().create(drag_name, command_ + ": drag"); }
  catch (const soilcfd::ConfigError &e) { fail(e.what()); }

  if (!atom->radius_flag || !atom->rmass_flag)
    fail("needs per-particle radius and mass: use 'atom_style sphere' or 'granular'");

  // Per-atom fluid state and drag sums travel with their atoms (sorting, migration).
  // The fluid force of the last step is this fix's per-atom output: f_ID[1], f_ID[2],
  // f_ID[3] in dumps and variables.
  peratom_flag = 1;
  size_peratom_cols = 3;
  peratom_freq = 1;
  // The last step's fluid force also goes into restart files: velocity Verlet's first
  // half-kick after a restart uses it, as it would have without the stop.
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  create_attribute = 1;
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixCoupleSoil::~FixCoupleSoil()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(fluid);
  memory->destroy(dragsum);
  memory->destroy(fluidforce);
}

int FixCoupleSoil::setmask()
{
  return FixConst::POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixCoupleSoil::fail(const std::string &msg)
{
  const std::string full = command_ + ": " + msg;
  // error->all prints to LIGGGHTS' screen and log; during soilFoam's quiet runs the screen
  // is not the terminal, so the message goes to stderr too.
  if (comm->me == 0 && screen != stdout) fprintf(stderr, "ERROR: %s\n", full.c_str());
  error->all(FLERR, full.c_str());
  throw 0;  // not reached: error->all exits
}

void FixCoupleSoil::init()
{
  // Gravity comes from the script's own 'fix gravity', so it is stated once.
  gravity[0] = gravity[1] = gravity[2] = 0.0;
  bool found = false;
  for (int i = 0; i < modify->nfix; i++) {
    if (strcmp(modify->fix[i]->style, "gravity") == 0) {
      static_cast<FixGravity *>(modify->fix[i])->get_gravity(gravity);
      found = true;
      break;
    }
  }
  if (buoyancy_ && !found)
    fail("buoyancy needs the gravity vector: add 'fix ID all gravity MAG vector X Y Z' "
         "before this fix, or set 'buoyancy no'");
}

void FixCoupleSoil::setup(int)
{
  // The force at the start of a run is velocity Verlet's first half-kick. Once the fix
  // has a last step's fluid force (from the previous run, or from a restart file) that is
  // the one used, as it would be without the new setup; the fluid state it came from is
  // not kept. Only the very first setup evaluates it (particles not in the fluid yet).
  if (have_last) {
    double **f = atom->f;
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < 3; k++) f[i][k] += fluidforce[i][k];
    return;
  }
  apply(false);
}

void FixCoupleSoil::post_force(int)
{
  apply(true);
  ++nsteps;
  have_last = true;
}

void FixCoupleSoil::reset_accumulators()
{
  // The sub-cycle's mean drag is kept as the last one before the sums start again: how
  // fast it changes tells the adaptive interval and the guards (coupling_rates.hpp).
  const int n = atom->nlocal;
  for (int i = 0; i < n; i++) {
    double *acc = dragsum[i];
    if (nsteps > 0)
      for (int k = 0; k < 3; k++) acc[DragRecord::LastFx + k] = acc[DragRecord::Fx + k] / nsteps;
    acc[DragRecord::Fx] = acc[DragRecord::Fy] = acc[DragRecord::Fz] = acc[DragRecord::Beta] = 0.0;
    acc[DragRecord::CacheWindow] = 0.0;  // the porosity is new: evaluate the drag law again
    for (int k = 0; k < 3; k++) acc[DragRecord::StartVx + k] = atom->v[i][k];
  }
  nsteps = 0;
}

// The drag law (for Di Felice a log, two exps and a pow: most of this fix's cost) is
// evaluated again only when the slip leaves a window around the slip of its last
// evaluation in this sub-cycle. The window is slip_tol over the law's sensitivity
// s = dln(beta)/dln(slip) there (measured with one more evaluation), so that beta errs by
// about slip_tol at most: narrow where the drag is quadratic, wide in the Stokes regime
// (s -> 0), where a packing's grains sit with a slip that jitters about zero. Slips below
// that of Re = 1e-3 are measured as if at it; the window is at most half the slip.
double FixCoupleSoil::slip_window(double d, double n, double slip, double beta) const
{
  // beta: the law's own value at this slip (without the formulation's factor)
  if (slip_tol <= 0.0) return 0.0;
  const double floor = 1e-3 * mu_fluid / (n * rho_fluid * d);
  const double s1 = slip > floor ? slip : floor;
  const double b1 = slip > floor ? beta : drag_->beta({d, rho_fluid, mu_fluid, n, s1});
  const double b2 = drag_->beta({d, rho_fluid, mu_fluid, n, 1.01 * s1});
  const double sensitivity = b1 > 0.0 ? fabs(log(b2 / b1)) / log(1.01) : 1.0;
  const double w = sensitivity > 2.0 * slip_tol ? slip_tol / sensitivity : 0.5;
  return w * s1;
}

// Explicit drag is unstable once dt exceeds 2 m/beta (the particle response time): said
// once, on the rank where it happens first, before the run goes bad.
void FixCoupleSoil::warn_explicit(int i, double beta, double n)
{
  warned_explicit = true;
  const double tau = atom->rmass[i] / beta;
  char buf[512];
  snprintf(buf, sizeof buf,
           "explicit drag is unstable here: particle %ld at porosity %.3f has dt_DEM/tau_eff = %.3g > 2 "
           "(tau_eff = m/beta = %.3g s). Remedy: implicit yes, or a DEM timestep of at most %.3g s",
           static_cast<long>(atom->tag[i]), n, update->dt / tau, tau, tau);
  fprintf(stderr, "WARNING: %s: %s\n", command_.c_str(), buf);
  error->warning(FLERR, (command_ + ": " + buf).c_str());
}

void FixCoupleSoil::check_in_box(int i)
{
  const double *x = atom->x[i];
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  for (int d = 0; d < 3; d++) {
    if (domain->periodicity[d]) continue;
    if (x[d] < lo[d] || x[d] > hi[d]) {
      char buf[512];
      const char axis = "xyz"[d];
      snprintf(buf, sizeof buf,
               "particle %ld left the DEM domain at step %ld: %c = %g m, box %c from %g to %g m. "
               "Keep it in with a wall (fix wall/gran) or enlarge the region of create_box",
               static_cast<long>(atom->tag[i]), static_cast<long>(update->ntimestep), axis, x[d],
               axis, lo[d], hi[d]);
      if (screen != stdout) fprintf(stderr, "ERROR: %s: %s\n", command_.c_str(), buf);
      error->one(FLERR, (command_ + ": " + buf).c_str());
    }
  }
}

/* ----------------------------------------------------------------------
   drag (and buoyancy) from the current velocity and the frozen fluid state
------------------------------------------------------------------------- */

void FixCoupleSoil::apply(bool accumulate)
{
  double **v = atom->v;
  double **f = atom->f;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;

  for (int i = 0; i < nlocal; i++) {
    check_in_box(i);
    const double *s = fluid[i];
    double *ff = fluidforce[i];
    ff[0] = ff[1] = ff[2] = 0.0;
    if (s[FluidRecord::Cell] == 0.0) continue;  // not in the fluid: no force, no cost

    const double n = s[FluidRecord::Porosity];
    const double d = 2.0 * radius[i];
    // Continuity correction: the fluid velocity seen over the sub-cycle answers the
    // particle's own change of velocity since its start as the mixture's continuity
    // n U + (1 - n) v = const requires, U* = U_n - a (v - v_n) with a = (1 - n)/n. Without
    // it the grains of a packing, relaxing within tau_eff to the frozen U_n, hand the next
    // fluid step -a times their velocity: for n < 0.5 that alternates and grows once the
    // interval is several tau_eff (README, Stability). At a steady state v = v_n: no effect.
    const double a = continuity_ ? (1.0 - n) / n : 0.0;
    const double *v0 = &dragsum[i][DragRecord::StartVx];
    double ur[3];
    for (int k = 0; k < 3; k++)
      ur[k] = s[FluidRecord::Ux + k] - a * (v[i][k] - v0[k]) - v[i][k];
    const double slip = sqrt(ur[0] * ur[0] + ur[1] * ur[1] + ur[2] * ur[2]);
    double *cache = &dragsum[i][DragRecord::CacheSlip];
    double beta;
    if (cache[2] > 0.0 && fabs(slip - cache[0]) <= cache[2]) {
      beta = cache[1];
    } else {
      const double law = drag_->beta({d, rho_fluid, mu_fluid, n, slip});
      beta = law * soilcfd::dragFactor(model_, n);
      cache[0] = slip;
      cache[1] = beta;
      cache[2] = slip_window(d, n, slip, law);
    }
    // Backward-Euler form of velocity Verlet's half-kick, v' = v + dt/(2m) beta (1+a) (u* - v'):
    // the same as explicit drag when beta dt/m << 1, and bounded (no overshoot of the fluid
    // velocity) for fine sand in a packing where m/beta is shorter than the sub-cycle.
    if (implicit_) beta /= 1.0 + 0.5 * beta * (1.0 + a) * dt / rmass[i];
    else if (!warned_explicit && beta * (1.0 + a) * dt > 2.0 * rmass[i]) warn_explicit(i, beta * (1.0 + a), n);

    const double fd[3] = {beta * ur[0], beta * ur[1], beta * ur[2]};
    f[i][0] += fd[0];
    f[i][1] += fd[1];
    f[i][2] += fd[2];
    ff[0] = fd[0];
    ff[1] = fd[1];
    ff[2] = fd[2];
    if (buoyancy_) {
      const double vol = soilcfd::sphereVolume(d);
      for (int k = 0; k < 3; k++) {
        double fb = -rho_fluid * vol * gravity[k];
        if (model_ == soilcfd::Formulation::A) fb -= vol * s[FluidRecord::GradPx + k];
        f[i][k] += fb;
        ff[k] += fb;
      }
    }
    if (accumulate) {
      double *acc = dragsum[i];
      acc[DragRecord::Fx] += fd[0];
      acc[DragRecord::Fy] += fd[1];
      acc[DragRecord::Fz] += fd[2];
      acc[DragRecord::Beta] += beta;
    }
  }
}

/* ----------------------------------------------------------------------
   per-atom arrays
------------------------------------------------------------------------- */

void FixCoupleSoil::grow_arrays(int nmax)
{
  memory->grow(fluid, nmax, FluidRecord::size, "couple/soil:fluid");
  memory->grow(dragsum, nmax, DragRecord::size, "couple/soil:dragsum");
  memory->grow(fluidforce, nmax, 3, "couple/soil:fluidforce");
  array_atom = fluidforce;
}

void FixCoupleSoil::copy_arrays(int i, int j, int)
{
  memcpy(fluid[j], fluid[i], sizeof(double) * FluidRecord::size);
  memcpy(dragsum[j], dragsum[i], sizeof(double) * DragRecord::size);
  memcpy(fluidforce[j], fluidforce[i], sizeof(double) * 3);
}

void FixCoupleSoil::set_arrays(int i)
{
  memset(fluid[i], 0, sizeof(double) * FluidRecord::size);
  memset(dragsum[i], 0, sizeof(double) * DragRecord::size);
  memset(fluidforce[i], 0, sizeof(double) * 3);
}

int FixCoupleSoil::pack_exchange(int i, double *buf)
{
  memcpy(buf, fluid[i], sizeof(double) * FluidRecord::size);
  memcpy(buf + FluidRecord::size, dragsum[i], sizeof(double) * DragRecord::size);
  return FluidRecord::size + DragRecord::size;
}

int FixCoupleSoil::unpack_exchange(int nlocal, double *buf)
{
  memcpy(fluid[nlocal], buf, sizeof(double) * FluidRecord::size);
  memcpy(dragsum[nlocal], buf + FluidRecord::size, sizeof(double) * DragRecord::size);
  return FluidRecord::size + DragRecord::size;
}

// Restart chunk: the last step's fluid force (velocity Verlet's half-kick) and the last
// sub-cycle's mean drag (the adaptive interval's force change), so a resumed run goes on
// as the uninterrupted one would.
namespace { const int kRestartSize = 1 + 3 + 3; }

int FixCoupleSoil::pack_restart(int i, double *buf)
{
  buf[0] = kRestartSize;  // LAMMPS convention: the chunk's length first
  memcpy(buf + 1, fluidforce[i], sizeof(double) * 3);
  // What the next sub-cycle would keep as its last mean drag (reset_accumulators)
  for (int k = 0; k < 3; k++)
    buf[4 + k] = nsteps > 0 ? dragsum[i][DragRecord::Fx + k] / nsteps : dragsum[i][DragRecord::LastFx + k];
  return kRestartSize;
}

void FixCoupleSoil::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  memcpy(fluidforce[nlocal], &extra[nlocal][m + 1], sizeof(double) * 3);
  memcpy(&dragsum[nlocal][DragRecord::LastFx], &extra[nlocal][m + 4], sizeof(double) * 3);
  have_last = true;
}

int FixCoupleSoil::size_restart(int)
{
  return kRestartSize;
}

int FixCoupleSoil::maxsize_restart()
{
  return kRestartSize;
}

double FixCoupleSoil::memory_usage()
{
  return static_cast<double>(atom->nmax) * (FluidRecord::size + DragRecord::size + 3) * sizeof(double);
}
