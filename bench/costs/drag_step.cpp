// What the fix's per-DEM-step drag costs, without the hosts: GrainDrag::begin and step (the
// code fix couple/soil calls) on a contact-free cloud that settles from rest through still
// water, as cases/cloud's grains do (d = 0.5 mm, rho_p 2650, porosity 0.9 +- 0.01, dt 5e-6 s,
// a new fluid state every 100 steps). The records are laid out as the fix lays them (one
// block, rows aligned to a cache line), and the velocity is advanced with the force each step.
//
//   drag_step [--quick] [--law NAME]   one CSV row: law, grains, steps, ns per grain-step,
//                                      the share of grain-steps that evaluated the law, and
//                                      the final mean velocity (a check that two builds
//                                      computed the same thing)
//
// Instruction counts (valgrind --tool=callgrind) compare two builds on a busy machine: the
// count is the same whatever else runs.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "soilcfd/dem_engine.hpp"
#include "soilcfd/drag.hpp"
#include "soilcfd/grain_drag.hpp"
#include "soilcfd/registry.hpp"
#include "soilcfd/settings.hpp"

using namespace soilcfd;

int main(int argc, char** argv) {
  bool quick = false;
  std::string law = "difelice";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    else if (!std::strcmp(argv[i], "--law") && i + 1 < argc) law = argv[++i];
    else { std::fprintf(stderr, "usage: drag_step [--quick] [--law NAME]\n"); return 2; }
  }
  const int n = quick ? 2000 : 20736, steps = quick ? 2000 : 4000, every = 100;
  const double d = 5e-4, rhoP = 2650.0, rhoF = 1000.0, mu = 1e-3, dt = 5e-6;
  const double mass = rhoP * 3.14159265358979 / 6.0 * d * d * d, perMass = 1.0 / mass;
  const double gravity[3] = {0.0, 0.0, -9.81};

  GrainDrag drag(DragRegistry::instance().create(law, "drag_step", fixCoupleSoilSettings().defaults()), {});
  drag.setFluid(rhoF, mu);
  drag.setGravity(gravity);

  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  std::vector<double> fluid(static_cast<size_t>(FluidRecord::size) * n, 0.0), v(3 * n), f(3 * n, 0.0);
  for (int i = 0; i < n; ++i) {
    double* s = &fluid[static_cast<size_t>(FluidRecord::size) * i];
    s[FluidRecord::Porosity] = 0.9 + 0.01 * jitter(rng);
    s[FluidRecord::Cell] = s[FluidRecord::CellRank] = 1.0;
    for (int k = 0; k < 3; ++k) v[3 * i + k] = 1e-4 * jitter(rng);
  }
  const size_t row = DragRecord::size;
  double* records = static_cast<double*>(::operator new[](sizeof(double) * row * n, std::align_val_t(64)));
  std::memset(records, 0, sizeof(double) * row * n);

  long long evaluations = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int step = 0; step < steps; ++step) {
    if (step % every == 0)
      for (int i = 0; i < n; ++i)
        drag.begin(&fluid[FluidRecord::size * static_cast<size_t>(i)], records + row * i, {d, mass, &v[3 * i]},
                   step ? every : 0);
    for (int i = 0; i < n; ++i) {
      double* r = records + row * i;
      double force[3];
      const unsigned flags = drag.step<true>(&fluid[FluidRecord::size * static_cast<size_t>(i)], r, &v[3 * i], dt,
                                             force, [&] { return Grain{d, mass, &v[3 * i]}; });
      evaluations += flags != 0;
      for (int k = 0; k < 3; ++k) v[3 * i + k] += dt * (force[k] * perMass + gravity[k]);  // nve's two half-kicks
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double vz = 0.0;
  for (int i = 0; i < n; ++i) vz += v[3 * i + 2] / n;
  ::operator delete[](records, std::align_val_t(64));
  const double grainSteps = static_cast<double>(n) * steps;
  std::printf("law,grains,steps,ns_per_grain_step,evaluated_share,mean_vz\n%s,%d,%d,%.3f,%.5f,%.9e\n", law.c_str(),
              n, steps, 1e9 * seconds / grainSteps, evaluations / grainSteps, vz);
  return 0;
}
