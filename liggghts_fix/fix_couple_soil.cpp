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
  fluid(NULL), record(NULL), forcerows(NULL), nsteps(0), evaluations(0), grainsteps(0), stepseconds(0.0), have_last(false)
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
  memory->destroy(record);
  memory->sfree(forcerows);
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
      for (int k = 0; k < 3; k++) f[i][k] += record[i][DragRecord::ForceX + k];
    return;
  }
  apply(false);
}

void FixCoupleSoil::post_force(int)
{
  // Timed here, inside LIGGGHTS' step, so that the coupled run itself tells what its
  // per-step drag costs (soilFoam's breakdown), at the same machine speed as the rest.
  const double start = MPI_Wtime();
  apply(true);
  stepseconds += MPI_Wtime() - start;
  ++nsteps;
  have_last = true;
}

// The fluid state is new (the adapter has just written it): what stays fixed over the
// sub-cycle is worked out here once, not at every DEM step. The sub-cycle's mean drag is
// kept as the last one before the sums start again: how fast it changes tells the
// adaptive interval and the guards (coupling_rates.hpp).
void FixCoupleSoil::begin_subcycle()
{
  const int n = atom->nlocal;
  double **v = atom->v;
  for (int i = 0; i < n; i++) {
    double *r = record[i];
    const double *s = fluid[i];
    if (nsteps > 0)
      for (int k = 0; k < 3; k++) r[DragRecord::LastFx + k] = r[DragRecord::Fx + k] / nsteps;
    r[DragRecord::Fx] = r[DragRecord::Fy] = r[DragRecord::Fz] = r[DragRecord::Beta] = 0.0;
    r[DragRecord::CacheWindow] = -1.0;  // the porosity is new: evaluate the drag law again
    if (s[FluidRecord::Cell] == 0.0) {  // not in the fluid: no force, no cost in the DEM steps
      r[DragRecord::Gain] = 0.0;
      r[DragRecord::ForceX] = r[DragRecord::ForceY] = r[DragRecord::ForceZ] = 0.0;
      continue;
    }
    // Continuity correction: the fluid velocity seen over the sub-cycle answers the
    // particle's own change of velocity since its start as the mixture's continuity
    // n U + (1 - n) v = const requires, U* = U_n - a (v - v_n) with a = (1 - n)/n. Without
    // it the grains of a packing, relaxing within tau_eff to the frozen U_n, hand the next
    // fluid step -a times their velocity: for n < 0.5 that alternates and grows once the
    // interval is several tau_eff (README, Stability). At a steady state v = v_n: no effect.
    // The slip is then U* - v = W - Gain v with W = U_n + a v_n and Gain = 1 + a.
    const double por = s[FluidRecord::Porosity];
    const double a = continuity_ ? (1.0 - por) / por : 0.0;
    r[DragRecord::Gain] = 1.0 + a;
    const double vol = soilcfd::sphereVolume(2.0 * atom->radius[i]);
    for (int k = 0; k < 3; k++) {
      r[DragRecord::Wx + k] = s[FluidRecord::Ux + k] + a * v[i][k];
      double fb = 0.0;
      if (buoyancy_) {
        fb = -rho_fluid * vol * gravity[k];
        if (model_ == soilcfd::Formulation::A) fb -= vol * s[FluidRecord::GradPx + k];
      }
      r[DragRecord::Bx + k] = fb;
    }
  }
  nsteps = 0;
}

// The drag law (for Di Felice a log, two exps and a pow: most of this fix's cost) is
// evaluated again only when the slip leaves a window around the slip u of its last
// evaluation in this sub-cycle. A slip change w moves beta by about beta s w / u, with
// s = dln(beta)/dln(slip) the law's sensitivity, and the force beta u by beta s w (u + w) / u;
// the window keeps that within slip_tol of the larger of the drag and the grain's weight in
// the fluid. So where the drag carries the grain (settling, seepage) beta errs by about
// slip_tol, and where it is small beside the weight (a packing's grains jittering about
// zero slip, Stokes regime: s -> 0) the window is wide. Slips below that of Re = 1e-3 count
// as that one; s is taken as the larger of its values at both ends of the window (it grows
// with the slip in the Stokes regime), and a window never spans more than a 20 % change of
// beta. A negative window: evaluate at every step; an infinite one: beta does not depend on
// the slip.
double FixCoupleSoil::slip_window(int i, double d, double n, double slip, double beta) const
{
  if (slip_tol <= 0.0) return -1.0;
  const double floor = 1e-3 * mu_fluid / (n * rho_fluid * d);
  const double u = slip > floor ? slip : floor;
  const double weight =
      fabs(atom->rmass[i] - (buoyancy_ ? rho_fluid * soilcfd::sphereVolume(d) : 0.0)) * gravity_magnitude();
  const double allowed = slip_tol * fmax(beta * slip, weight);
  auto window = [&](double s) {
    if (!(s > 0.0)) return HUGE_VAL;
    const double k = beta * s / u;  // force change per (slip change x slip)
    const double w = 0.5 * (-slip + sqrt(slip * slip + 4.0 * allowed / k));
    return fmin(w, 0.2 * u / s);
  };
  const double s0 = fabs(drag_->slope({d, rho_fluid, mu_fluid, n, u}));
  const double w0 = window(s0);
  if (w0 == HUGE_VAL) return w0;
  return window(fmax(s0, fabs(drag_->slope({d, rho_fluid, mu_fluid, n, u + w0}))));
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

void FixCoupleSoil::left_box(int i, int axis)
{
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  char buf[512];
  const char name = "xyz"[axis];
  snprintf(buf, sizeof buf,
           "particle %ld left the DEM domain at step %ld: %c = %g m, box %c from %g to %g m. "
           "Keep it in with a wall (fix wall/gran) or enlarge the region of create_box",
           static_cast<long>(atom->tag[i]), static_cast<long>(update->ntimestep), name, atom->x[i][axis],
           name, lo[axis], hi[axis]);
  if (screen != stdout) fprintf(stderr, "ERROR: %s: %s\n", command_.c_str(), buf);
  error->one(FLERR, (command_ + ": " + buf).c_str());
}

/* ----------------------------------------------------------------------
   drag (and buoyancy) from the current velocity and the frozen fluid state
------------------------------------------------------------------------- */

void FixCoupleSoil::apply(bool accumulate)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const int nlocal = atom->nlocal;
  // LIGGGHTS drops a particle that leaves a fixed boundary at the next reneighbouring and
  // only counts it as lost later; here it is named at once.
  double lo[3], hi[3];
  for (int k = 0; k < 3; k++) {
    const bool periodic = domain->periodicity[k];
    lo[k] = periodic ? -HUGE_VAL : domain->boxlo[k];
    hi[k] = periodic ? HUGE_VAL : domain->boxhi[k];
  }

  long long coupled = 0;
  for (int i = 0; i < nlocal; i++) {
    const double *xi = x[i];
    for (int k = 0; k < 3; k++)
      if (!(xi[k] >= lo[k] && xi[k] <= hi[k])) left_box(i, k);
    double *r = record[i];
    const double gain = r[DragRecord::Gain];
    if (gain == 0.0) continue;  // not in the fluid (its force was zeroed by begin_subcycle)
    ++coupled;
    double ur[3];
    for (int k = 0; k < 3; k++) ur[k] = r[DragRecord::Wx + k] - gain * v[i][k];
    const double slip = sqrt(ur[0] * ur[0] + ur[1] * ur[1] + ur[2] * ur[2]);
    if (!(fabs(slip - r[DragRecord::CacheSlip]) <= r[DragRecord::CacheWindow])) evaluate_drag(i, slip);
    const double beta = r[DragRecord::CacheBeta];
    for (int k = 0; k < 3; k++) {
      const double fd = beta * ur[k];
      const double total = fd + r[DragRecord::Bx + k];
      f[i][k] += total;
      r[DragRecord::ForceX + k] = total;
      if (accumulate) r[DragRecord::Fx + k] += fd;
    }
    if (accumulate) r[DragRecord::Beta] += beta;
  }
  if (accumulate) grainsteps += coupled;
}

// The drag coefficient at this slip, as the DEM step uses it: the law's, times the
// formulation's factor, in the backward-Euler form of velocity Verlet's half-kick,
// v' = v + dt/(2m) beta Gain (u* - v'), which is the same as explicit drag when
// beta dt/m << 1 and bounded (no overshoot of the fluid velocity) for fine sand in a
// packing where m/beta is shorter than the sub-cycle. Kept with its slip window.
void FixCoupleSoil::evaluate_drag(int i, double slip)
{
  double *r = record[i];
  const double n = fluid[i][FluidRecord::Porosity];
  const double d = 2.0 * atom->radius[i];
  const double gain = r[DragRecord::Gain];
  const double m = atom->rmass[i];
  double beta = drag_->beta({d, rho_fluid, mu_fluid, n, slip}) * soilcfd::dragFactor(model_, n);
  if (implicit_) beta /= 1.0 + 0.5 * beta * gain * update->dt / m;
  else if (!warned_explicit && beta * gain * update->dt > 2.0 * m) warn_explicit(i, beta * gain, n);
  r[DragRecord::CacheSlip] = slip;
  r[DragRecord::CacheBeta] = beta;
  r[DragRecord::CacheWindow] = slip_window(i, d, n, slip, beta);
  ++evaluations;
}

/* ----------------------------------------------------------------------
   per-atom arrays
------------------------------------------------------------------------- */

void FixCoupleSoil::grow_arrays(int nmax)
{
  memory->grow(fluid, nmax, FluidRecord::size, "couple/soil:fluid");
  memory->grow(record, nmax, DragRecord::size, "couple/soil:record");
  // The per-atom output is three columns of the record: rows of their own that point there
  forcerows = static_cast<double **>(memory->srealloc(forcerows, sizeof(double *) * nmax, "couple/soil:forcerows"));
  for (int i = 0; i < nmax; i++) forcerows[i] = &record[i][DragRecord::ForceX];
  array_atom = forcerows;
}

void FixCoupleSoil::copy_arrays(int i, int j, int)
{
  memcpy(fluid[j], fluid[i], sizeof(double) * FluidRecord::size);
  memcpy(record[j], record[i], sizeof(double) * DragRecord::size);
}

void FixCoupleSoil::set_arrays(int i)
{
  memset(fluid[i], 0, sizeof(double) * FluidRecord::size);
  memset(record[i], 0, sizeof(double) * DragRecord::size);  // Gain 0: not in the fluid yet
}

int FixCoupleSoil::pack_exchange(int i, double *buf)
{
  memcpy(buf, fluid[i], sizeof(double) * FluidRecord::size);
  memcpy(buf + FluidRecord::size, record[i], sizeof(double) * DragRecord::size);
  return FluidRecord::size + DragRecord::size;
}

int FixCoupleSoil::unpack_exchange(int nlocal, double *buf)
{
  memcpy(fluid[nlocal], buf, sizeof(double) * FluidRecord::size);
  memcpy(record[nlocal], buf + FluidRecord::size, sizeof(double) * DragRecord::size);
  return FluidRecord::size + DragRecord::size;
}

// Restart chunk: the last step's fluid force (velocity Verlet's half-kick) and the last
// sub-cycle's mean drag (the adaptive interval's force change), so a resumed run goes on
// as the uninterrupted one would.
namespace { const int kRestartSize = 1 + 3 + 3; }

int FixCoupleSoil::pack_restart(int i, double *buf)
{
  buf[0] = kRestartSize;  // LAMMPS convention: the chunk's length first
  memcpy(buf + 1, &record[i][DragRecord::ForceX], sizeof(double) * 3);
  // What the next sub-cycle would keep as its last mean drag (begin_subcycle)
  for (int k = 0; k < 3; k++)
    buf[4 + k] = nsteps > 0 ? record[i][DragRecord::Fx + k] / nsteps : record[i][DragRecord::LastFx + k];
  return kRestartSize;
}

void FixCoupleSoil::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  memcpy(&record[nlocal][DragRecord::ForceX], &extra[nlocal][m + 1], sizeof(double) * 3);
  memcpy(&record[nlocal][DragRecord::LastFx], &extra[nlocal][m + 4], sizeof(double) * 3);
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
  return static_cast<double>(atom->nmax) * (FluidRecord::size + DragRecord::size + 1) * sizeof(double);
}
