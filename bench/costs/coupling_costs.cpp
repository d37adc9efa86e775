// What the coupling costs per particle per coupling step, and what it skips, measured on
// the adapter alone (no LIGGGHTS, no OpenFOAM: the same code soilFoam calls, fed with
// particles placed at random in a box lattice of cells of 5 d).
//
//   coupling_costs [--quick]      one CSV row per experiment on stdout
//
// Experiments (column `experiment`):
//   growth       N = 1k ... 100k particles at a fixed solid fraction (0.1, the cloud's),
//                the mesh growing with them: cost per particle per coupling of locate,
//                void fraction, forces (deposit + conservation check), exchange (sorting
//                and sampling) and the rates of the adaptive interval / guards
//   outside      the same particles all above the mesh (in air): what they cost
//   hint         the general locator (face walk) with the cell of the step before as the
//                hint, against no hint (bin search), on the same hex lattice
//   empty_cells  1000 particles, 1x ... 1000x as many empty cells: the adapter's work
//   smooth       void fraction `smooth` with R = 1, 1.5, 2 cells, 30k particles (10k quick),
//                on the lattice (index arithmetic) and with the general locator on the same
//                cells (bins of cell centres); the model's cost follows the cells in the
//                kernel, 4.4 (R/h)^3
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "mesh_fixtures.hpp"
#include "model_settings.hpp"
#include "soilcfd/coupling_map.hpp"
#include "soilcfd/coupling_rates.hpp"
#include "soilcfd/void_fraction.hpp"
#include "soilcfd/settings.hpp"

using namespace soilcfd;

namespace {

struct Particles {
  std::vector<double> x, v, r, m, drag, fluid;
  LocalParticles view() {
    LocalParticles p;
    p.count = static_cast<int>(r.size());
    p.x = x.data(); p.v = v.data(); p.radius = r.data(); p.mass = m.data();
    p.drag = drag.data(); p.fluid = fluid.data(); p.stepsAccumulated = 100;
    return p;
  }
};

Particles scatter(int n, Box where, unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(where.min.x, where.max.x), uy(where.min.y, where.max.y),
      uz(where.min.z, where.max.z), uf(-1, 1);
  p.x.resize(3 * n); p.v.resize(3 * n); p.r.assign(n, 0.5); p.m.assign(n, 2650 * 0.5236);
  p.drag.assign(static_cast<size_t>(DragRecord::size) * n, 0.0);
  p.fluid.assign(static_cast<size_t>(FluidRecord::size) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    p.x[3 * i] = ux(rng); p.x[3 * i + 1] = uy(rng); p.x[3 * i + 2] = uz(rng);
    for (int k = 0; k < 3; ++k) p.v[3 * i + k] = 0.01 * uf(rng);
    for (int k : {DragRecord::Fx, DragRecord::Fy, DragRecord::Fz, DragRecord::Beta})
      p.drag[DragRecord::size * i + k] = 100 * std::abs(uf(rng));
  }
  return p;
}

// Seconds of each phase per particle per coupling over `steps` couplings, particles moving
// a hundredth of a cell between them.
struct Cost { double locate, voidFraction, forces, exchange, rates, total; };

Cost measure(const CellLocator& loc, const VoidFractionModel& vf, Particles& p, int nCells, int steps) {
  CouplingMap map(loc, vf, MPI_COMM_SELF);
  CellExchange cells;
  std::vector<double> U(3 * static_cast<size_t>(nCells), 0.0), n(nCells, 0.9);
  Timers t;
  double rates = 0.0, sink = 0.0;
  ParticleRateInputs in;
  in.meshBox = loc.bounds(); in.h = 5.0; in.interval = 1e-3;
  for (int s = -1; s < steps; ++s) {  // step -1 warms up (first search, allocations): not timed
    if (s == 0) { t = Timers(); rates = 0.0; }
    for (size_t k = 0; k < p.x.size(); ++k) p.x[k] += 0.05 * p.v[k];
    LocalParticles view = p.view();
    cells.reset(nCells);
    map.mapParticles(view, cells, t);
    map.sampleFluid({U.data(), n.data(), nullptr}, view, t);
    const auto a = std::chrono::steady_clock::now();
    const CouplingRates r = measureParticleRates(view, in, MPI_COMM_SELF);
    rates += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    sink += r.particleCourant;
  }
  if (sink < 0) std::printf("#\n");  // keeps the rates from being optimised away
  const double per = 1.0 / (static_cast<double>(steps) * std::max<size_t>(1, p.r.size()));
  Cost c{t.seconds(Phase::Locate) * per, t.seconds(Phase::VoidFraction) * per, t.seconds(Phase::Forces) * per,
         t.seconds(Phase::Exchange) * per, rates * per, 0};
  c.total = c.locate + c.voidFraction + c.forces + c.exchange + c.rates;
  return c;
}

void row(const char* experiment, const std::string& model, long particles, long cells, const Cost& c) {
  std::printf("%s,%s,%ld,%ld,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f\n", experiment, model.c_str(), particles, cells,
              1e9 * c.locate, 1e9 * c.voidFraction, 1e9 * c.forces, 1e9 * c.exchange, 1e9 * c.rates, 1e9 * c.total);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int steps = quick ? 3 : 20;
  std::printf("experiment,model,particles,cells,locate_ns,void_fraction_ns,forces_ns,exchange_ns,rates_ns,total_ns\n");
  const double h = 5.0;  // cells of 5 d (d = 1)
  // Solid fraction 0.1 in cells of 125 d^3: 23.9 particles per cell.
  const double perCell = 0.1 * h * h * h / 0.5236;
  std::vector<long> sizes = quick ? std::vector<long>{1000, 10000} : std::vector<long>{1000, 3000, 10000, 30000, 100000};
  for (const std::string model : {"centre", "divided", "trilinear"}) {
    auto vf = VoidFractionRegistry::instance().create(model, "bench", couplingPropertiesSettings().defaults());
    for (long n : sizes) {
      const int side = std::max(2, static_cast<int>(std::lround(std::cbrt(n / perCell))));
      test::BoxSpec s{{0, 0, 0}, {h, h, h}, side, side, side};
      const PolyMesh mesh = test::hexMesh(s);
      auto loc = makeLocator(mesh, "auto", "bench");
      Particles p = scatter(static_cast<int>(n), loc->bounds(), 7);
      row("growth", model, n, mesh.nCells(), measure(*loc, *vf, p, mesh.nCells(), steps));
      if (n == 10000) {
        Box air = loc->bounds();
        const double top = air.max.z;
        air.min.z = top + 1.0; air.max.z = top + 20.0;
        Particles q = scatter(static_cast<int>(n), air, 8);
        row("outside", model, n, mesh.nCells(), measure(*loc, *vf, q, mesh.nCells(), steps));
      }
    }
  }
  {  // the general locator: hint (the step before's cell) against none
    auto vf = VoidFractionRegistry::instance().create("centre", "bench", couplingPropertiesSettings().defaults());
    test::BoxSpec s{{0, 0, 0}, {h, h, h}, 24, 24, 24};
    const PolyMesh mesh = test::hexMesh(s);
    PolyMeshLocator loc(mesh);
    Particles p = scatter(30000, loc.bounds(), 9);
    row("hint", "general+hint", 30000, mesh.nCells(), measure(loc, *vf, p, mesh.nCells(), steps));
    // No hint: the records say "not in fluid" before every step, so each search starts cold
    CouplingMap map(loc, *vf, MPI_COMM_SELF);
    CellExchange cells;
    Timers t;
    for (int k = 0; k < steps; ++k) {
      std::fill(p.fluid.begin(), p.fluid.end(), 0.0);
      LocalParticles view = p.view();
      cells.reset(mesh.nCells());
      map.mapParticles(view, cells, t);
    }
    Cost c{t.seconds(Phase::Locate) / (steps * 30000.0), 0, 0, 0, 0, 0};
    c.total = c.locate;
    row("hint", "general-no-hint", 30000, mesh.nCells(), c);
  }
  {  // empty cells: 1000 particles in one corner block, the mesh 1x ... 1000x larger
    auto vf = VoidFractionRegistry::instance().create("centre", "bench", couplingPropertiesSettings().defaults());
    for (int factor : quick ? std::vector<int>{1, 100} : std::vector<int>{1, 10, 100, 1000}) {
      const int side = static_cast<int>(std::lround(std::cbrt(1000 / perCell * factor)));
      test::BoxSpec s{{0, 0, 0}, {h, h, h}, side, side, side};
      const PolyMesh mesh = test::hexMesh(s);
      auto loc = makeLocator(mesh, "auto", "bench");
      const double edge = h * std::cbrt(1000 / perCell);
      Particles p = scatter(1000, {{0, 0, 0}, {edge, edge, edge}}, 10);
      row("empty_cells", "centre", 1000, mesh.nCells(), measure(*loc, *vf, p, mesh.nCells(), steps));
    }
  }
  {  // smooth: lattice against general locator, the kernel's radius in cells
    const long n = quick ? 10000 : 30000;
    const int side = static_cast<int>(std::lround(std::cbrt(n / perCell)));
    test::BoxSpec s{{0, 0, 0}, {h, h, h}, side, side, side};
    const PolyMesh mesh = test::hexMesh(s);
    auto lattice = makeLocator(mesh, "auto", "bench");
    PolyMeshLocator general(mesh);
    for (double cells : {1.0, 1.5, 2.0}) {
      auto vf = VoidFractionRegistry::instance().create(
          "smooth", "bench", test::voidFractionSettings("smooth", std::to_string(cells * h)));
      const CellLocator* locators[] = {lattice.get(), &general};
      char name[64];
      for (const CellLocator* loc : locators) {
        std::snprintf(name, sizeof name, "smooth R=%.1fh %s", cells, loc->name());
        Particles p = scatter(static_cast<int>(n), loc->bounds(), 11);
        row("smooth", name, n, mesh.nCells(), measure(*loc, *vf, p, mesh.nCells(), steps));
      }
    }
  }
  MPI_Finalize();
  return 0;
}
