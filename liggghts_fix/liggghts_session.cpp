/* ----------------------------------------------------------------------
   soilcfd - the in-process LIGGGHTS session, the DEM engine "liggghts"

   Creates LIGGGHTS on the CFD side's communicator, registers the fix styles
   couple/soil and nve/sphere/soil, runs the script and finds the one couple/soil
   fix in it. The session throws ConfigError (naming the script) if the script is missing,
   has no such fix, runs the DEM itself (unless allowPreRun), integrates no
   motion, or has no grains and inserts none. Each run() then checks that no
   grain was lost (RunError).

   No header: the session registers itself as the DEM engine "liggghts"
   (soilcfd::DemEngineRegistry, dem_engine.hpp), and soilFoam creates it by
   that name from a soilcfd::DemLaunch.
------------------------------------------------------------------------- */

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <utility>

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "fix_couple_soil.h"
#include "fix_nve_sphere_soil.h"
#include "fix_gravity.h"
#include "grain_census.h"
#include "input.h"
#include "lammps.h"
#include "liggghts_screen.h"
#include "modify.h"
#include "universe.h"
#include "update.h"
#include "soilcfd/dem_engine.hpp"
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

template <class Style>
LAMMPS_NS::Fix *createFix(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  return new Style(lmp, narg, arg);
}

// The fix styles this project adds to LIGGGHTS
const std::pair<const char *, FixCreator> kFixStyles[] = {
    {"couple/soil", &createFix<LAMMPS_NS::FixCoupleSoil>},
    {"nve/sphere/soil", &createFix<LAMMPS_NS::FixNVESphereSoil>},
};

// LIGGGHTS 3.8 appends a random remark to one error message in five when its version names
// the PUBLIC edition, through a pointer to a string already destroyed: bytes of garbage
// after the message. The same version in lower case (same length, so a restart header
// parses alike) has none.
void withoutErrorRemarks(LAMMPS_NS::LAMMPS *lmp) {
  char *edition = std::strstr(lmp->universe->version, "PUBLIC");
  if (edition) std::memcpy(edition, "public", 6);
}

// The steps the input script runs by itself, counted by a `run` command that wraps
// LIGGGHTS' own while the script is read (Input::command_map is private: the same access
// as for the fix map above).
using CommandCreator = void (*)(LAMMPS_NS::LAMMPS *, int, char **);
using CommandMapMember = std::map<std::string, CommandCreator> *LAMMPS_NS::Input::*;

CommandMapMember commandMapMember();
template <CommandMapMember Member>
struct CommandMapAccess {
  friend CommandMapMember commandMapMember() { return Member; }
};
template struct CommandMapAccess<&LAMMPS_NS::Input::command_map>;

// The line LIGGGHTS is executing (Input::line, protected), for error messages
using LineMember = char *LAMMPS_NS::Input::*;
LineMember lineMember();
template <LineMember Member>
struct LineAccess {
  friend LineMember lineMember() { return Member; }
};
template struct LineAccess<&LAMMPS_NS::Input::line>;

LAMMPS_NS::LAMMPS *gLammps = nullptr;
std::string currentCommand() {
  const char *line = gLammps && gLammps->input ? gLammps->input->*lineMember() : nullptr;
  return line ? std::string(line) : std::string();
}

CommandCreator gLiggghtsRun = nullptr;
long long gScriptSteps = 0;

void countedRun(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  const long long before = lmp->update->ntimestep;
  gLiggghtsRun(lmp, narg, arg);
  gScriptSteps += lmp->update->ntimestep - before;
}

// Reads the script with its `run` commands counted
long long readScriptCountingRuns(LAMMPS_NS::LAMMPS *lmp, const std::string &script) {
  std::map<std::string, CommandCreator> &commands = *(lmp->input->*commandMapMember());
  auto run = commands.find("run");
  gScriptSteps = 0;
  if (run != commands.end()) {
    gLiggghtsRun = run->second;
    run->second = &countedRun;
  }
  lmp->input->file(script.c_str());
  if (run != commands.end()) run->second = gLiggghtsRun;
  return gScriptSteps;
}

class LiggghtsSession final : public soilcfd::DemEngine {
 public:
  LiggghtsSession(MPI_Comm comm, const soilcfd::DemLaunch &opt) : options_(opt) {
    if (!std::ifstream(opt.script))
      throw soilcfd::ConfigError("LIGGGHTS input script '" + opt.script +
                                 "' not found (couplingProperties: demScript, relative to the CFD case)");
    std::vector<std::string> args = {"liggghts", "-log", opt.logFile};
    // The script learns of a restart through two variables of its own (docs/user/restart.md)
    std::vector<std::pair<std::string, std::string>> variables = opt.variables;
    variables.push_back({"restarted", opt.resumed ? "1" : "0"});
    variables.push_back({"restart_file", opt.resumed ? opt.restartFile : "none"});
    for (const auto &v : variables) {
      args.push_back("-var");
      args.push_back(v.first);
      args.push_back(v.second);
    }
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(&a[0]);
    MPI_Comm_dup(comm, &comm_);
    lmp_ = new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), comm_);
    withoutErrorRemarks(lmp_);
    census_ = soilcfd::GrainCensus(lmp_);
    // LIGGGHTS gives rank 0 a screen (stdout) and the others none; every rank gets one
    // whose errors reach stderr
    printsToStdout_ = lmp_->screen != nullptr;
    lmp_->screen = soilcfd::openLiggghtsScreen(printsToStdout_);
    gLammps = lmp_;
    soilcfd::setLiggghtsCommandSource(&currentCommand);
    for (const auto &style : kFixStyles) (lmp_->modify->*fixMapMember())->insert({style.first, style.second});
    soilcfd::setLiggghtsActivity("reading " + opt.script);
    scriptSteps_ = readScriptCountingRuns(lmp_, opt.script);
    soilcfd::setLiggghtsActivity("running the coupled sub-cycles");

    for (int i = 0; i < lmp_->modify->nfix; i++)
      if (std::string(lmp_->modify->fix[i]->style) == "couple/soil") {
        if (fix_) throw soilcfd::ConfigError(opt.script + ": more than one 'couple/soil' fix; use one");
        fix_ = static_cast<LAMMPS_NS::FixCoupleSoil *>(lmp_->modify->fix[i]);
      }
    if (!fix_)
      throw soilcfd::ConfigError(opt.script + ": no 'fix ID all couple/soil ...' command; the coupled "
                                 "solver needs one (see docs/user/fix_couple_soil.md)");
    checkScript();
  }

  ~LiggghtsSession() override {
    soilcfd::setLiggghtsCommandSource(nullptr);
    gLammps = nullptr;
    delete lmp_;
    MPI_Comm_free(&comm_);
  }

  double timestep() const override { return lmp_->update->dt; }
  int stepsPerCoupling() const override { return fix_->every(); }
  soilcfd::Formulation formulation() const override { return fix_->model(); }
  std::string fixCommand() const override { return fix_->command(); }
  bool implicitDrag() const override { return fix_->implicit_drag(); }
  double gravity() const override { return fix_->gravity_magnitude(); }
  soilcfd::Vec3 gravityVector() const override {
    double g[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < lmp_->modify->nfix; i++)
      if (std::string(lmp_->modify->fix[i]->style) == "gravity") {
        double gi[3];
        static_cast<LAMMPS_NS::FixGravity *>(lmp_->modify->fix[i])->get_gravity(gi);
        for (int k = 0; k < 3; k++) g[k] += gi[k];
      }
    return {g[0], g[1], g[2]};
  }
  void setFluidProperties(double rho, double mu) override { fix_->set_fluid_properties(rho, mu); }
  long long globalCount() const override { return static_cast<long long>(lmp_->atom->natoms); }
  void box(double lo[3], double hi[3]) const override {
    for (int k = 0; k < 3; k++) {
      lo[k] = lmp_->domain->boxlo[k];
      hi[k] = lmp_->domain->boxhi[k];
    }
  }
  double time() const override { return lmp_->update->get_cur_time(); }
  long long step() const override { return static_cast<long long>(lmp_->update->ntimestep); }

  void writeRestart(const std::string &file) override {
    // write_restart neither checks its fwrite nor its fclose, and stops the process if it
    // cannot open the file: soilFoam proves the folder writable before, and checks and
    // renames the (temporary) file after.
    // Quoted: a '#' or a space in the case's path is then part of the name (soilFoam refuses
    // the characters quotes cannot protect: demCoupling::checkSettings).
    quiet([&] { lmp_->input->one(("write_restart \"" + file + "\"").c_str()); });
    // write_restart re-initialises LIGGGHTS and migrates particles between ranks, so the
    // neighbour lists of the last run are stale: the next run sets up again.
    setupNeeded_ = true;
  }

  soilcfd::StepDragStats stepDragStats() const override {
    soilcfd::StepDragStats st;
    st.grainSteps = fix_->grain_steps();
    st.evaluations = fix_->drag_law_evaluations();
    st.seconds = fix_->step_seconds();
    st.withHalfKick = fix_->folds_integration();
    return st;
  }

  void prepare() override {
    // `run 0` sets LIGGGHTS up (neighbour lists, ghosts, fix init) and writes the start
    // state's output. Its setup also clears the fix's per-particle fluid state, so the
    // fluid is sampled after it; the coupled runs then continue without a new setup.
    restoreClock();
    quiet([&] { lmp_->input->one("run 0 post no"); });
    restoreClock();
    census_.remember();
  }

  void run(int steps) override {
    fix_->begin_subcycle();
    char cmd[64];
    std::snprintf(cmd, sizeof cmd, setupNeeded_ ? "run %d post no" : "run %d pre no post no", steps);
    setupNeeded_ = false;
    quiet([&] { lmp_->input->one(cmd); });
    census_.check();
    census_.remember();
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
    p.id = atom->tag;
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

  // Runs `command` with LIGGGHTS' screen output to the log only (quietDem on); its errors
  // still reach stderr (liggghts_screen.h).
  template <class Command>
  void quiet(Command command) {
    if (options_.quietRuns) soilcfd::forwardLiggghtsScreen(false);
    command();
    soilcfd::forwardLiggghtsScreen(printsToStdout_);
  }

  // What a script for the coupled run must not do or lack, found once it has been read:
  // a run of its own (the DEM clock would be ahead of the fluid's), no time integration
  // (the grains would never move), no grains and none to come.
  void checkScript() {
    LAMMPS_NS::Update *u = lmp_->update;
    if (scriptSteps_ > 0 && !options_.allowPreRun) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%lld steps, to t = %g s", scriptSteps_, u->get_cur_time());
      throw soilcfd::ConfigError(
          options_.script + ": the script runs the DEM itself (a `run` command: " + buf +
          " before the coupling starts), so the DEM clock would run ahead of the fluid's. Remove the run command: "
          "soilFoam drives the runs. A stage that only prepares the grains (filling a hopper, say) is allowed with "
          "`demPreRun on;` in constant/couplingProperties");
    }
    bool integrated = false;
    for (int i = 0; i < lmp_->modify->nfix; i++)
      if (lmp_->modify->fix[i]->time_integrate) integrated = true;
    if (!integrated)
      throw soilcfd::ConfigError(options_.script +
                                 ": no fix integrates the grains' motion, so they would never move. Add one "
                                 "after the particles are defined, e.g. `fix integr all nve/sphere`");
    bool inserts = false;
    for (int i = 0; i < lmp_->modify->nfix; i++)
      if (std::strncmp(lmp_->modify->fix[i]->style, "insert/", 7) == 0) inserts = true;
    if (census_.count() == 0 && !inserts)
      throw soilcfd::ConfigError(options_.script +
                                 ": the script creates no grains and inserts none (no fix insert/*): there is "
                                 "nothing to couple. Create them (create_atoms, read_data, read_restart) or "
                                 "insert them");
  }

  soilcfd::DemLaunch options_;
  MPI_Comm comm_;
  LAMMPS_NS::LAMMPS *lmp_ = nullptr;
  LAMMPS_NS::FixCoupleSoil *fix_ = nullptr;
  soilcfd::GrainCensus census_{nullptr};
  bool printsToStdout_ = false;
  long long scriptSteps_ = 0;  // DEM steps the script ran by itself
  bool setupNeeded_ = false;
  std::vector<double> wrapped_;  // wrappedPositions()
};

// Registered from this file, which is part of soilFoam itself: liggghts_fix is an OBJECT
// library (liggghts_fix/CMakeLists.txt), and a linker keeps every object file it is given,
// so this registration runs although nothing names a symbol of this file. In a static
// archive it would be dropped (no symbol of it is referenced), and a shared library that
// nothing references may be left unloaded (--as-needed).
std::unique_ptr<soilcfd::DemEngine> startLiggghts(const std::string &, MPI_Comm comm, const soilcfd::DemLaunch &launch) {
  return std::make_unique<LiggghtsSession>(comm, launch);
}

const soilcfd::FactoryRegistrar<soilcfd::DemEngineRegistry> registerLiggghts(
    "liggghts", "LIGGGHTS 3.8 in this process, with the fix couple/soil", &startLiggghts);

}  // namespace
