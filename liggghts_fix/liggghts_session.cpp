/* ----------------------------------------------------------------------
   soilcfd - the in-process LIGGGHTS session
------------------------------------------------------------------------- */

#include "liggghts_session.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "fix_couple_soil.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"
#include "soilcfd/errors.hpp"

namespace {

// LIGGGHTS 3.8 compiles its fix styles in and keeps the name -> creator map private
// (Modify::fix_map). An explicit template instantiation may name a private member, which
// yields a pointer-to-member to that map; inserting our creator before the input script is
// read makes "couple/soil" a style like any other.
using FixCreator = LAMMPS_NS::Fix *(*)(LAMMPS_NS::LAMMPS *, int, char **);
using FixMapMember = std::map<std::string, FixCreator> *LAMMPS_NS::Modify::*;

FixMapMember fixMapMember();
template <FixMapMember Member>
struct FixMapAccess {
  friend FixMapMember fixMapMember() { return Member; }
};
template struct FixMapAccess<&LAMMPS_NS::Modify::fix_map>;

LAMMPS_NS::Fix *createFixCoupleSoil(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  return new LAMMPS_NS::FixCoupleSoil(lmp, narg, arg);
}

// If LIGGGHTS stops the process during a quiet run (its error->all calls exit), point the
// user at the message, which went to the log only.
const char *gQuietLog = nullptr;
void reportQuietExit() {
  if (!gQuietLog) return;
  std::fprintf(stderr, "LIGGGHTS stopped during the coupled run; its message is at the end of %s:\n",
               gQuietLog);
  std::ifstream log(gQuietLog);
  std::string line, last[6];
  int n = 0;
  while (std::getline(log, line)) last[n++ % 6] = line;
  for (int k = std::max(0, n - 6); k < n; ++k) std::fprintf(stderr, "  %s\n", last[k % 6].c_str());
}

class LiggghtsSession final : public soilcfd::DemEngine {
 public:
  LiggghtsSession(MPI_Comm comm, const soilcfd::LiggghtsOptions &opt) : options_(opt) {
    if (!std::ifstream(opt.script))
      throw soilcfd::ConfigError("LIGGGHTS input script '" + opt.script +
                                 "' not found (couplingProperties: demScript, relative to the CFD case)");
    std::vector<std::string> args = {"liggghts", "-log", opt.logFile};
    for (const auto &v : opt.variables) {
      args.push_back("-var");
      args.push_back(v.first);
      args.push_back(v.second);
    }
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(&a[0]);
    MPI_Comm_dup(comm, &comm_);
    lmp_ = new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), comm_);
    (lmp_->modify->*fixMapMember())->insert({"couple/soil", &createFixCoupleSoil});
    lmp_->input->file(opt.script.c_str());

    for (int i = 0; i < lmp_->modify->nfix; i++)
      if (std::string(lmp_->modify->fix[i]->style) == "couple/soil") {
        if (fix_) throw soilcfd::ConfigError(opt.script + ": more than one 'couple/soil' fix; use one");
        fix_ = static_cast<LAMMPS_NS::FixCoupleSoil *>(lmp_->modify->fix[i]);
      }
    if (!fix_)
      throw soilcfd::ConfigError(opt.script + ": no 'fix ID all couple/soil ...' command; the coupled "
                                 "solver needs one (see README, The fix)");
    std::atexit(reportQuietExit);
  }

  ~LiggghtsSession() override {
    delete lmp_;
    MPI_Comm_free(&comm_);
  }

  double timestep() const override { return lmp_->update->dt; }
  int stepsPerCoupling() const override { return fix_->every(); }
  soilcfd::Formulation formulation() const override { return fix_->model(); }
  std::string fixCommand() const override { return fix_->command(); }
  bool implicitDrag() const override { return fix_->implicit_drag(); }
  double gravity() const override { return fix_->gravity_magnitude(); }
  void setFluidProperties(double rho, double mu) override { fix_->set_fluid_properties(rho, mu); }
  long long globalCount() const override { return static_cast<long long>(lmp_->atom->natoms); }
  double time() const override { return lmp_->update->get_cur_time(); }
  long long step() const override { return static_cast<long long>(lmp_->update->ntimestep); }

  void writeRestart(const std::string &file) override {
    // write_restart neither checks its fwrite nor its fclose, and stops the process if it
    // cannot open the file: soilFoam proves the folder writable before, and checks and
    // renames the (temporary) file after.
    quiet([&] { lmp_->input->one(("write_restart " + file).c_str()); });
    // write_restart re-initialises LIGGGHTS and migrates particles between ranks, so the
    // neighbour lists of the last run are stale: the next run sets up again.
    setupNeeded_ = true;
  }

  soilcfd::StepDragStats stepDragStats() const override {
    soilcfd::StepDragStats st;
    st.grainSteps = fix_->grain_steps();
    st.evaluations = fix_->drag_law_evaluations();
    st.seconds = fix_->step_seconds();
    return st;
  }

  void prepare() override {
    // `run 0` sets LIGGGHTS up (neighbour lists, ghosts, fix init) and writes the start
    // state's output. Its setup also clears the fix's per-particle fluid state, so the
    // fluid is sampled after it; the coupled runs then continue without a new setup.
    restoreClock();
    quiet([&] { lmp_->input->one("run 0 post no"); });
    restoreClock();
  }

  void run(int steps) override {
    fix_->begin_subcycle();
    char cmd[64];
    std::snprintf(cmd, sizeof cmd, setupNeeded_ ? "run %d post no" : "run %d pre no post no", steps);
    setupNeeded_ = false;
    quiet([&] { lmp_->input->one(cmd); });
  }

  soilcfd::LocalParticles particles() override {
    soilcfd::LocalParticles p;
    LAMMPS_NS::Atom *atom = lmp_->atom;
    p.count = atom->nlocal;
    if (p.count > 0) {
      p.x = wrappedPositions();
      p.v = atom->v[0];
      p.radius = atom->radius;
      p.mass = atom->rmass;
    }
    p.drag = fix_->drag_data();
    p.fluid = fix_->fluid_data();
    p.stepsAccumulated = fix_->steps_accumulated();
    return p;
  }

 private:
  // A restarted DEM (read_restart) has its step count, but LIGGGHTS 3.8 starts its clock
  // at 0 on the first run; with the coupling's fixed timestep the time is steps x dt, so
  // the script's `time` goes on from the restart.
  void restoreClock() {
    LAMMPS_NS::Update *u = lmp_->update;
    if (u->ntimestep == 0) return;
    u->atime = static_cast<double>(u->ntimestep) * u->dt;
    u->atimestep = u->ntimestep;
  }

  // Positions as the fluid sees them. A grain that crossed a periodic face stays outside
  // LIGGGHTS' box until its next re-neighbouring (its neighbour lists refer to it there, so
  // it cannot be moved in place); the coupling maps its image inside the box instead, so it
  // keeps its drag and buoyancy. Without periodic axes, or with every grain inside, the
  // DEM's own array.
  const double *wrappedPositions() {
    LAMMPS_NS::Atom *atom = lmp_->atom;
    LAMMPS_NS::Domain *domain = lmp_->domain;
    const int n = atom->nlocal;
    double **x = atom->x;
    bool outside = false;
    for (int k = 0; k < 3 && !outside; k++) {
      if (!domain->periodicity[k]) continue;
      for (int i = 0; i < n; i++)
        if (x[i][k] < domain->boxlo[k] || x[i][k] >= domain->boxhi[k]) { outside = true; break; }
    }
    if (!outside) return x[0];
    wrapped_.assign(x[0], x[0] + 3 * static_cast<std::size_t>(n));
    for (int k = 0; k < 3; k++) {
      if (!domain->periodicity[k]) continue;
      const double lo = domain->boxlo[k], length = domain->prd[k];
      for (int i = 0; i < n; i++) {
        double &xi = wrapped_[3 * static_cast<std::size_t>(i) + k];
        xi -= std::floor((xi - lo) / length) * length;
        if (xi >= lo + length) xi = lo;  // round-off of a grain just below lo
      }
    }
    return wrapped_.data();
  }

  // Runs `command` with LIGGGHTS' screen output to the log only (quietDem on).
  template <class Command>
  void quiet(Command command) {
    FILE *screen = lmp_->screen;
    if (options_.quietRuns && screen) {
      if (!devnull_) devnull_ = std::fopen("/dev/null", "w");
      lmp_->screen = devnull_;
      gQuietLog = options_.logFile.c_str();
    }
    command();
    lmp_->screen = screen;
    gQuietLog = nullptr;
  }

  soilcfd::LiggghtsOptions options_;
  MPI_Comm comm_;
  LAMMPS_NS::LAMMPS *lmp_ = nullptr;
  LAMMPS_NS::FixCoupleSoil *fix_ = nullptr;
  FILE *devnull_ = nullptr;
  bool setupNeeded_ = false;
  std::vector<double> wrapped_;  // wrappedPositions()
};

}  // namespace

namespace soilcfd {

std::unique_ptr<DemEngine> startLiggghts(MPI_Comm comm, const LiggghtsOptions &options) {
  return std::make_unique<LiggghtsSession>(comm, options);
}

}  // namespace soilcfd
