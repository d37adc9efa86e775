/* ----------------------------------------------------------------------
   soilcfd - the grain count of the coupled run (grain_census.h)
------------------------------------------------------------------------- */

#include "grain_census.h"

#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"
#include "soilcfd/errors.hpp"

namespace soilcfd {

namespace {

bool styleStartsWith(const LAMMPS_NS::Fix *f, const char *prefix) {
  return std::strncmp(f->style, prefix, std::strlen(prefix)) == 0;
}

}  // namespace

long long GrainCensus::count() const {
  long long local = lmp_->atom->nlocal, total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, lmp_->world);
  return total;
}

// fix insert/* keeps the global count it has inserted (its vector's first entry)
double GrainCensus::insertedByFixes() const {
  double n = 0.0;
  LAMMPS_NS::Modify *modify = lmp_->modify;
  for (int i = 0; i < modify->nfix; i++)
    if (styleStartsWith(modify->fix[i], "insert/")) n += modify->fix[i]->compute_vector(0);
  return n;
}

// fix massflow/mesh with delete_atoms yes keeps the global count it has deleted (entry 6)
double GrainCensus::deletedByFixes() const {
  double n = 0.0;
  LAMMPS_NS::Modify *modify = lmp_->modify;
  for (int i = 0; i < modify->nfix; i++)
    if (styleStartsWith(modify->fix[i], "massflow/mesh")) n += modify->fix[i]->compute_vector(5);
  return n;
}

void GrainCensus::remember() {
  count_ = count();
  inserted_ = insertedByFixes();
  deleted_ = deletedByFixes();
  time_ = lmp_->update->get_cur_time();
  LAMMPS_NS::Atom *atom = lmp_->atom;
  ids_.assign(atom->tag, atom->tag + atom->nlocal);
  x_.resize(3 * static_cast<size_t>(atom->nlocal));
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) x_[3 * i + k] = atom->x[i][k];
}

bool GrainCensus::firstLost(int &id, double pos[3]) const {
  LAMMPS_NS::Atom *atom = lmp_->atom;
  MPI_Comm world = lmp_->world;
  if (atom->map_style == 0) return false;  // ids cannot be looked up (no atom_modify map)
  // Grains that are no longer here: moved to another rank, or lost
  std::vector<int> gone;
  std::vector<double> goneX;
  for (size_t k = 0; k < ids_.size(); k++) {
    const int i = atom->map(ids_[k]);
    if (i < 0 || i >= atom->nlocal) {
      gone.push_back(ids_[k]);
      goneX.insert(goneX.end(), &x_[3 * k], &x_[3 * k] + 3);
    }
  }
  int ranks = 1;
  MPI_Comm_size(world, &ranks);
  std::vector<int> counts(ranks), offsets(ranks, 0), counts3(ranks), offsets3(ranks, 0);
  const int mine = static_cast<int>(gone.size());
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int r = 1; r < ranks; r++) offsets[r] = offsets[r - 1] + counts[r - 1];
  for (int r = 0; r < ranks; r++) counts3[r] = 3 * counts[r], offsets3[r] = 3 * offsets[r];
  const int all = offsets[ranks - 1] + counts[ranks - 1];
  std::vector<int> ids(all);
  std::vector<double> xs(3 * static_cast<size_t>(all));
  MPI_Allgatherv(gone.data(), mine, MPI_INT, ids.data(), counts.data(), offsets.data(), MPI_INT, world);
  MPI_Allgatherv(goneX.data(), 3 * mine, MPI_DOUBLE, xs.data(), counts3.data(), offsets3.data(), MPI_DOUBLE,
                 world);
  // A grain that moved is held by some rank now
  std::vector<int> held(all, 0), heldAnywhere(all, 0);
  for (int k = 0; k < all; k++) {
    const int i = atom->map(ids[k]);
    held[k] = (i >= 0 && i < atom->nlocal) ? 1 : 0;
  }
  MPI_Allreduce(held.data(), heldAnywhere.data(), all, MPI_INT, MPI_MAX, world);
  int best = -1;
  for (int k = 0; k < all; k++)
    if (!heldAnywhere[k] && (best < 0 || ids[k] < ids[best])) best = k;
  if (best < 0) return false;
  id = ids[best];
  for (int k = 0; k < 3; k++) pos[k] = xs[3 * best + k];
  return true;
}

void GrainCensus::check() const {
  const long long now = count();
  const double inserted = insertedByFixes() - inserted_;
  const double deleted = deletedByFixes() - deleted_;
  const long long expected = count_ + static_cast<long long>(inserted + 0.5) - static_cast<long long>(deleted + 0.5);
  if (now >= expected) return;
  const long long lost = expected - now;
  char buf[1024];
  int n = std::snprintf(buf, sizeof buf,
                        "%lld grain%s lost by LIGGGHTS between t = %.6g s and t = %.6g s: it holds %lld, "
                        "expected %lld (%lld before, %.0f inserted, %.0f deleted by the script's fixes)",
                        lost, lost == 1 ? " was" : "s were", time_, lmp_->update->get_cur_time(), now, expected,
                        count_, inserted, deleted);
  int id = 0;
  double x[3];
  // With grains also deleted on purpose in the interval, the first missing one may be one of those
  if (deleted == 0.0 && firstLost(id, x) && n < static_cast<int>(sizeof buf))
    n += std::snprintf(buf + n, sizeof buf - n, "; first: id %d, at (%.6g, %.6g, %.6g) m at t = %.6g s", id, x[0],
                       x[1], x[2], time_);
  throw RunError(std::string(buf) +
                 ". LIGGGHTS drops a grain that leaves a fixed boundary of its box or one that becomes unstable, "
                 "and `thermo_modify lost ignore` hides it: keep the grains in with walls (fix wall/gran) or a "
                 "larger create_box region, check the timestep against the contact stiffness, or delete grains on "
                 "purpose with fix massflow/mesh ... delete_atoms yes");
}

}  // namespace soilcfd
