/* ----------------------------------------------------------------------
   soilcfd - LIGGGHTS/OpenFOAM coupling for soils: fix couple/soil
------------------------------------------------------------------------- */

#include "fix_couple_soil.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_gravity.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "soilcfd/dem_engine.hpp"
#include "soilcfd/errors.hpp"
#include "soilcfd/settings.hpp"

using namespace LAMMPS_NS;
using soilcfd::DragRecord;

// LIGGGHTS appends "(file:line)" to its messages: the file's name, not the build machine's path.
#define HERE "fix_couple_soil.cpp", __LINE__
using soilcfd::FluidRecord;

/* ---------------------------------------------------------------------- */

FixCoupleSoil::FixCoupleSoil(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg),
  every_(100), warned_explicit(false), warned_law(false), gravity_fix(NULL), folded_groupbits(0),
  fluid(NULL), record(NULL), record_rows(0), forcerows(NULL), nsteps(0), evaluations(0), grainsteps(0), stepseconds(0.0), have_last(false), kicked(false)
{
  for (int i = 0; i < narg; i++) { command_ += (i ? " " : ""); command_ += arg[i]; }
  command_ = "fix " + command_;

  if (igroup != 0)
    fail("group must be 'all': every particle occupies pore volume and feels the fluid");

  // The keywords, their kinds, ranges and defaults are declared once (adapter/src/settings_fix.cpp).
  const soilcfd::SettingTable &table = soilcfd::fixCoupleSoilSettings();
  std::vector<std::pair<std::string, std::string>> given;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      fail(std::string("keyword '") + arg[iarg] + "' needs a value; " + table.allowedList());
    given.emplace_back(arg[iarg], arg[iarg + 1]);
  }
  try {
    const soilcfd::Settings set = table.parse(given, command_);
    every_ = static_cast<int>(set.integer("every"));
    soilcfd::GrainDragOptions opt;
    opt.model = soilcfd::FormulationRegistry::instance().create(set.text("model"), command_ + ": model");
    opt.buoyancy = set.flag("buoyancy");
    opt.implicit = set.flag("implicit");
    opt.continuity = set.flag("continuity");
    opt.slipTol = set.real("slip_tol");
    drag_name = set.text("drag");
    // The law reads its own coefficients (drag_*.cpp) from the fix's keywords
    drag_.reset(new soilcfd::GrainDrag(
        soilcfd::DragRegistry::instance().create(drag_name, command_ + ": drag", set), opt));
  } catch (const soilcfd::ConfigError &e) { fail(e.what()); }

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
  if (record) free(record[0]);
  memory->sfree(record);
  memory->sfree(forcerows);
}

int FixCoupleSoil::setmask()
{
  return FixConst::POST_FORCE | FixConst::PRE_EXCHANGE;
}

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::error_all_shown(LAMMPS *lmp, const char *file, int line, const std::string &msg)
{
  // error->all prints to LIGGGHTS' screen and log only
  if (lmp->comm->me == 0 && lmp->screen != stdout) fprintf(stderr, "ERROR: %s\n", msg.c_str());
  lmp->error->all(file, line, msg.c_str());
}

void FixCoupleSoil::fail(const std::string &msg)
{
  // Messages from the adapter already start with the command they were given.
  const std::string full = msg.compare(0, command_.size(), command_) == 0 ? msg : command_ + ": " + msg;
  error_all_shown(lmp, HERE, full);
  // Error::all stops the run on every rank (MPI_Finalize, exit) but is not declared
  // [[noreturn]]. Should a LIGGGHTS build return from it, the fix must not go on half made:
  // the error goes up as the coupling's own (soilFoam reports a ConfigError and stops).
  throw soilcfd::ConfigError(full);
}

void FixCoupleSoil::init()
{
  // The fluid side is in SI (the mesh, transportProperties): so must the DEM be.
  if (strcmp(update->unit_style, "si") != 0)
    fail(std::string("the script's units are '") + update->unit_style +
         "', the coupling works in SI (the mesh, transportProperties); write 'units si' in the script");

  // Gravity comes from the script's own 'fix gravity', so it is stated once. Its vector is
  // read at each sub-cycle's start (begin_subcycle): that fix may be initialised after this
  // one, and its magnitude may be a variable.
  gravity_fix = NULL;
  std::string gravityIds;
  int self = -1;
  for (int i = 0; i < modify->nfix; i++) {
    Fix *other = modify->fix[i];
    if (other == this) self = i;
    if (strcmp(other->style, "gravity") == 0) {
      if (!gravityIds.empty())
        fail("more than one 'fix gravity' (" + gravityIds + ", " + other->id +
             "): buoyancy needs one gravity vector; keep one");
      gravity_fix = static_cast<FixGravity *>(other);
      gravityIds = other->id;
    }
  }
  if (drag_->options().buoyancy && gravityIds.empty())
    fail("buoyancy needs the gravity vector: add 'fix ID all gravity MAG vector X Y Z' "
         "before this fix, or set 'buoyancy no'");
  collect_group_conflicts(self);
  check_group_conflicts();
}

namespace {
// Post-force fixes that set forces instead of adding to them: the fluid's force must come
// before them, or it is added to what they have set.
bool sets_forces(const char *style)
{
  static const char *const styles[] = {"freeze", "setforce", "aveforce", "lineforce", "planeforce", "enforce2d"};
  for (const char *s : styles)
    if (strcmp(style, s) == 0) return true;
  return false;
}

std::string named(const Fix *f) { return std::string("'fix ") + f->id + " " + f->style + "'"; }
}  // namespace

// Scripts the drag cannot be added to as written: a grain in both groups of a conflict.
// Which grains are in a group is only known from the atoms, and grains may be inserted
// after init: the conflicts are checked at init and again at every sub-cycle's start.
void FixCoupleSoil::collect_group_conflicts(int self)
{
  conflicts.clear();
  folded_groupbits = 0;
  int integrators = 0;
  std::vector<const Fix *> folding, setting, before, integrating;
  for (int i = 0; i < modify->nfix; i++) {
    const Fix *other = modify->fix[i];
    if (other->time_integrate) {
      integrators |= other->groupbit;
      integrating.push_back(other);
    }
    if (strcmp(other->style, "nve/sphere/soil") == 0) {
      folding.push_back(other);
      folded_groupbits |= other->groupbit;
    }
    if (sets_forces(other->style)) {
      setting.push_back(other);
      if (i < self) before.push_back(other);  // LIGGGHTS applies post-force fixes in this order
    }
  }
  for (const Fix *f : before)
    conflicts.push_back({f->groupbit, integrators,
                         named(f) + " is defined before this fix, so the fluid's force is added after it "
                         "has set the forces and the grains it holds move; define it after the couple/soil fix" +
                             (folding.empty() ? std::string() : std::string(
                                 ", and hold no grain that nve/sphere/soil integrates (integrate those with "
                                 "nve/sphere)"))});
  // nve/sphere/soil adds the drag of its grains after every post-force fix
  for (const Fix *f : setting)
    for (const Fix *fold : folding)
      conflicts.push_back({f->groupbit, fold->groupbit,
                           named(f) + " sets the force of grains that " + named(fold) + " integrates, which "
                           "adds their drag after every post-force fix, so it is added to the force set: "
                           "integrate the grains it holds with nve/sphere"});
  // A grain integrated twice moves twice per step (LIGGGHTS only warns, in its log), and with
  // nve/sphere/soil it also gets its drag twice: any two integrators sharing grains are refused
  for (size_t a = 0; a < integrating.size(); a++)
    for (size_t b = a + 1; b < integrating.size(); b++) {
      const bool bothFold = strcmp(integrating[a]->style, "nve/sphere/soil") == 0 &&
                            strcmp(integrating[b]->style, "nve/sphere/soil") == 0;
      conflicts.push_back({integrating[a]->groupbit, integrating[b]->groupbit,
                           named(integrating[a]) + " and " + named(integrating[b]) + " both integrate some grains, "
                           "which then move twice per step" +
                               std::string(bothFold ? " and get their drag twice" : "") +
                               ": give each grain one integrator"});
    }
}

void FixCoupleSoil::check_group_conflicts()
{
  if (conflicts.empty()) return;
  const int none = static_cast<int>(conflicts.size());
  int local = none;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal && local == none; i++)
    for (int c = 0; c < none; c++)
      if ((mask[i] & conflicts[c].bitsA) && (mask[i] & conflicts[c].bitsB)) { local = c; break; }
  int first = none;
  MPI_Allreduce(&local, &first, 1, MPI_INT, MPI_MIN, world);
  if (first < none) fail(conflicts[first].message);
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
  check_in_box();
  apply<false>([](int) { return true; }, [](int) {});
}

// LIGGGHTS drops a particle that has left a fixed boundary when it exchanges atoms, at the
// next reneighbouring, and only counts it as lost later: here, just before, it is named.
void FixCoupleSoil::pre_exchange()
{
  check_in_box();
}

void FixCoupleSoil::check_in_box()
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  double lo[3], hi[3];
  for (int k = 0; k < 3; k++) {
    const bool periodic = domain->periodicity[k];
    lo[k] = periodic ? -HUGE_VAL : domain->boxlo[k];
    hi[k] = periodic ? HUGE_VAL : domain->boxhi[k];
  }
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++)
      if (!(x[i][k] >= lo[k] && x[i][k] <= hi[k])) left_box(i, k);  // NaN too
}

void FixCoupleSoil::post_force(int)
{
  // Timed here, inside LIGGGHTS' step, so that the coupled run itself tells what its
  // per-step drag costs (soilFoam's breakdown), at the same machine speed as the rest.
  const double start = MPI_Wtime();
  const int *mask = atom->mask;
  const int folded = folded_groupbits;
  if (!folded)
    apply<true>([](int) { return true; }, [](int) {});
  else if (!(folded & 1))  // not group all: the others' drag is added here
    apply<true>([mask, folded](int i) { return !(mask[i] & folded); }, [](int) {});
  stepseconds += MPI_Wtime() - start;
  ++nsteps;
  have_last = true;
}

// The fluid state is new (the adapter has just written it): what stays fixed over the
// sub-cycle is worked out here once per grain, not at every DEM step (grain_drag.hpp).
void FixCoupleSoil::begin_subcycle()
{
  double gravity[3] = {0.0, 0.0, 0.0};
  if (gravity_fix) gravity_fix->get_gravity(gravity);
  drag_->setGravity(gravity);
  // A particle with a position that is not a number may never trigger a reneighbouring
  check_in_box();
  check_group_conflicts();  // grains inserted since
  const int n = atom->nlocal;
  for (int i = 0; i < n; i++) drag_->begin(fluid[i], record[i], grain(i), nsteps);
  nsteps = 0;
}

soilcfd::Grain FixCoupleSoil::grain(int i) const
{
  return {2.0 * atom->radius[i], atom->rmass[i], atom->v[i]};
}

// Explicit drag is unstable once dt exceeds 2 m/beta (the particle response time): said
// once, on the rank where it happens first, before the run goes bad.
void FixCoupleSoil::warn_explicit(int i)
{
  warned_explicit = true;
  const double por = fluid[i][FluidRecord::Porosity];
  const double beta = record[i][DragRecord::CacheBeta] * record[i][DragRecord::Gain];
  const double tau = atom->rmass[i] / beta;
  char buf[512];
  snprintf(buf, sizeof buf,
           "explicit drag is unstable here: particle %ld at porosity %.3f has dt_DEM/tau_eff = %.3g > 2 "
           "(tau_eff = m/beta = %.3g s). Remedy: implicit yes, or a DEM timestep of at most %.3g s",
           static_cast<long>(atom->tag[i]), por, update->dt / tau, tau, tau);
  fprintf(stderr, "WARNING: %s: %s\n", command_.c_str(), buf);
  error->warning(HERE, (command_ + ": " + buf).c_str());
}

// A law used beyond the Reynolds numbers it holds for: said once, on the rank where it
// happens first.
void FixCoupleSoil::warn_beyond_law(int i)
{
  warned_law = true;
  const double *r = record[i];
  const double n = fluid[i][FluidRecord::Porosity];
  const double d = 2.0 * atom->radius[i];
  const double re = soilcfd::particleReynolds({d, drag_->fluidDensity(), drag_->fluidViscosity(), n, r[DragRecord::CacheSlip]});
  char buf[512];
  snprintf(buf, sizeof buf,
           "drag %s is used at Re_p = %.3g (particle %ld at step %ld), beyond the Re_p < %g it holds for: "
           "the drag there is too small. Use drag difelice, which holds at any Re_p",
           drag_name.c_str(), re, static_cast<long>(atom->tag[i]), static_cast<long>(update->ntimestep),
           drag_->law().maxReynolds());
  fprintf(stderr, "WARNING: %s: %s\n", command_.c_str(), buf);
  error->warning(HERE, (command_ + ": " + buf).c_str());
}

void FixCoupleSoil::left_box(int i, int axis)
{
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  const double *v = atom->v[i];
  const double speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double radii = speed * update->dt / atom->radius[i];  // its travel in the last step
  char buf[640];
  const char name = "xyz"[axis];
  const int n = snprintf(buf, sizeof buf,
           "particle %ld left the DEM domain at step %ld: %c = %g m, box %c from %g to %g m, at %g m/s. ",
           static_cast<long>(atom->tag[i]), static_cast<long>(update->ntimestep), name, atom->x[i][axis],
           name, lo[axis], hi[axis], speed);
  if (radii > 0.5)
    snprintf(buf + n, sizeof buf - n,
             "It moved %.3g of its radii in one DEM step, which no wall holds: the run blew up (see the "
             "warnings before this; a smaller timestep or every, larger cells, or adaptiveCoupling)",
             radii);
  else
    snprintf(buf + n, sizeof buf - n,
             "Keep it in with a wall (fix wall/gran) or enlarge the region of create_box");
  if (screen != stdout) fprintf(stderr, "ERROR: %s: %s\n", command_.c_str(), buf);
  error->one(HERE, (command_ + ": " + buf).c_str());
}

/* ----------------------------------------------------------------------
   drag (and buoyancy) from the current velocity and the frozen fluid state
------------------------------------------------------------------------- */

template <bool Accumulate, class Select, class Finish>
int FixCoupleSoil::apply(Select &&select, Finish &&finish)
{
  double **v = atom->v;
  double **f = atom->f;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  long long coupled = 0, evaluated = 0;
  int taken = 0;
  double *const records = record[0];  // one block (grow_arrays)
  for (int i = 0; i < nlocal; i++) {
    double *r = records + static_cast<size_t>(i) * DragRecord::size;
    __builtin_prefetch(r + 8 * DragRecord::size, 1);
    __builtin_prefetch(r + 8 * DragRecord::size + 8, 0);
    __builtin_prefetch(r + 8 * DragRecord::size + 16, 0);
    if (!select(i)) continue;
    ++taken;
    if (soilcfd::GrainDrag::inFluid(r)) {  // else its force was zeroed by begin_subcycle
      ++coupled;
      double force[3];
      const unsigned flags = drag_->step<Accumulate>(fluid[i], r, v[i], dt, force, [&] { return grain(i); });
      for (int k = 0; k < 3; k++) f[i][k] += force[k];
      if (flags) {
        ++evaluated;
        if ((flags & soilcfd::GrainDrag::ExplicitUnstable) && !warned_explicit) warn_explicit(i);
        if ((flags & soilcfd::GrainDrag::BeyondLaw) && !warned_law) warn_beyond_law(i);
      }
    }
    finish(i);
  }
  evaluations += evaluated;
  if (Accumulate) grainsteps += coupled;
  return taken;
}

// nve/sphere's final_integrate, with each grain's drag added to its force just before
void FixCoupleSoil::drag_and_kick(int groupbit, const Kick &kick)
{
  const double start = MPI_Wtime();
  double **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *rmass = atom->rmass, *radius = atom->radius;
  const int *mask = atom->mask;
  auto halfKick = [&](int i) {
    const double dtfm = kick.dtf / (rmass[i] * kick.massFactor);
    for (int k = 0; k < 3; k++) v[i][k] += dtfm * f[i][k];
    const double dtirotate = kick.dtfRotate / (radius[i] * radius[i] * rmass[i]);
    for (int k = 0; k < 3; k++) omega[i][k] += dtirotate * torque[i][k];
  };
  const int taken = (groupbit & 1)  // group all
      ? apply<true>([](int) { return true; }, halfKick)
      : apply<true>([mask, groupbit](int i) { return (mask[i] & groupbit) != 0; }, halfKick);
  kicked = kicked || taken > 0;
  stepseconds += MPI_Wtime() - start;
}

/* ----------------------------------------------------------------------
   per-atom arrays
------------------------------------------------------------------------- */

void FixCoupleSoil::grow_arrays(int nmax)
{
  memory->grow(fluid, nmax, FluidRecord::size, "couple/soil:fluid");
  // The records in one block aligned to a cache line, so that each row (three lines) starts
  // one: a DEM step then writes one line per grain (dem_engine.hpp)
  static_assert(DragRecord::size * sizeof(double) % 64 == 0, "a record is a whole number of cache lines");
  const size_t bytes = static_cast<size_t>(nmax > 0 ? nmax : 1) * DragRecord::size * sizeof(double);
  double *block = static_cast<double *>(aligned_alloc(64, bytes));
  if (!block) error->one(HERE, (command_ + ": out of memory for the particles' drag records").c_str());
  if (record) {
    const int kept = record_rows < nmax ? record_rows : nmax;
    memcpy(block, record[0], static_cast<size_t>(kept) * DragRecord::size * sizeof(double));
    free(record[0]);
  }
  record = static_cast<double **>(memory->srealloc(record, sizeof(double *) * (nmax > 0 ? nmax : 1), "couple/soil:record"));
  for (int i = 0; i < nmax; i++) record[i] = block + static_cast<size_t>(i) * DragRecord::size;
  if (nmax == 0) record[0] = block;
  record_rows = nmax;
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

// Restart chunk: the last step's fluid force (velocity Verlet's half-kick), the last
// sub-cycle's mean drag (the adaptive interval's force change), the last step's drag (the
// implicit integration's lag) and the way the slip last left its window (where the next
// window is laid: grain_drag.cpp), so a resumed run goes on as the uninterrupted one would.
// A chunk without the last (written before it was kept) resumes with the trend unknown.
namespace {
const int kRestartSize = 1 + 3 + 3 + 3 + 1;
const int kRestartSizeWithoutTrend = kRestartSize - 1;
}

int FixCoupleSoil::pack_restart(int i, double *buf)
{
  buf[0] = kRestartSize;  // LAMMPS convention: the chunk's length first
  memcpy(buf + 1, &record[i][DragRecord::ForceX], sizeof(double) * 3);
  // What the next sub-cycle would keep as its last mean drag (begin_subcycle)
  for (int k = 0; k < 3; k++)
    buf[4 + k] = nsteps > 0 ? record[i][DragRecord::Fx + k] / nsteps : record[i][DragRecord::LastFx + k];
  for (int k = 0; k < 3; k++) buf[7 + k] = record[i][DragRecord::ForceX + k] - record[i][DragRecord::Bx + k];
  buf[10] = record[i][DragRecord::CacheTrend];
  return kRestartSize;
}

void FixCoupleSoil::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  const int size = static_cast<int>(extra[nlocal][m]);
  if (size != kRestartSize && size != kRestartSizeWithoutTrend) {
    char buf[256];
    snprintf(buf, sizeof buf,
             "the restart file holds %d values per particle for this fix, this version writes %d and reads "
             "%d or %d: it was written by another version of couple/soil; resume with that version or start anew",
             size - 1, kRestartSize - 1, kRestartSize - 1, kRestartSizeWithoutTrend - 1);
    // error->one: a rank without particles never gets here
    if (screen != stdout) fprintf(stderr, "ERROR: %s: %s\n", command_.c_str(), buf);
    error->one(HERE, (command_ + ": " + buf).c_str());
  }
  memcpy(&record[nlocal][DragRecord::ForceX], &extra[nlocal][m + 1], sizeof(double) * 3);
  memcpy(&record[nlocal][DragRecord::LastFx], &extra[nlocal][m + 4], sizeof(double) * 3);
  // The drag is ForceX - Bx (grain_drag.hpp) until the next sub-cycle sets the buoyancy
  for (int k = 0; k < 3; k++)
    record[nlocal][DragRecord::Bx + k] = extra[nlocal][m + 1 + k] - extra[nlocal][m + 7 + k];
  record[nlocal][DragRecord::CacheTrend] = size == kRestartSize ? extra[nlocal][m + 10] : 0.0;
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
