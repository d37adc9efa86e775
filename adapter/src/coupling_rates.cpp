#include "soilcfd/coupling_rates.hpp"

#include <algorithm>
#include <cmath>

#include "soilcfd/buoyancy.hpp"

namespace soilcfd {

double timeToReach(const Box& box, Vec3 x, Vec3 v, double gravity) {
  const double dx = std::max({box.min.x - x.x, 0.0, x.x - box.max.x});
  const double dy = std::max({box.min.y - x.y, 0.0, x.y - box.max.y});
  const double dz = std::max({box.min.z - x.z, 0.0, x.z - box.max.z});
  const double gap = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (gap == 0.0) return CouplingRates::none;  // inside the box, yet not in a cell: a hole
  // Speed toward the box: the component along the outward gap, sign included.
  const double toward = -(v.x * (x.x > box.max.x ? dx : -dx) + v.y * (x.y > box.max.y ? dy : -dy) +
                          v.z * (x.z > box.max.z ? dz : -dz)) / gap;
  if (toward <= 0.0) return CouplingRates::none;
  // gap = u t + g t^2 / 2, gravity assumed to pull toward the box: the earliest arrival.
  if (gravity <= 0.0) return gap / toward;
  return (-toward + std::sqrt(toward * toward + 2.0 * gravity * gap)) / gravity;
}

double depthInside(const Box& box, Vec3 x) {
  return std::max(0.0, std::min({x.x - box.min.x, box.max.x - x.x, x.y - box.min.y, box.max.y - x.y,
                                 x.z - box.min.z, box.max.z - x.z}));
}

CouplingRates measureParticleRates(const LocalParticles& local, const ParticleRateInputs& in, MPI_Comm comm) {
  // maxima: particle Courant, force change, -entry time, -tau, entry lag
  double r[5] = {0.0, 0.0, -CouplingRates::none, -CouplingRates::none, 0.0};
  double energy = 0.0;
  const double perStep = local.stepsAccumulated > 0 ? 1.0 / local.stepsAccumulated : 0.0;
  for (int i = 0; i < local.count; ++i) {
    const Vec3 x = load3(local.x + 3 * i);
    const Vec3 v = load3(local.v + 3 * i);
    energy += 0.5 * local.mass[i] * dot(v, v);
    const double* fl = local.fluid + static_cast<std::size_t>(FluidRecord::size) * i;
    if (fl[FluidRecord::Cell] == 0.0) {
      r[2] = std::max(r[2], -timeToReach(in.meshBox, x, v, in.gravity));
      continue;
    }
    const double speed = norm(v);
    r[0] = std::max(r[0], speed * in.interval / in.h);
    const double* d = local.drag + static_cast<std::size_t>(DragRecord::size) * i;
    if (d[DragRecord::Beta] == 0.0 && speed > 0.0) {
      // Entered during the sub-cycle (no drag yet): it got this deep unseen.
      r[4] = std::max(r[4], std::min(depthInside(in.meshBox, x) / speed, in.interval));
    }
    const double m = local.mass[i];
    const double beta = d[DragRecord::Beta] * perStep;
    if (beta > 0.0) r[3] = std::max(r[3], -m / beta);
    // Buoyant weight, floored at a tenth of the weight for particles as dense as the fluid.
    const double rhoP = m / sphereVolume(2.0 * local.radius[i]);
    const double weight = m * in.gravity * std::max(std::abs(1.0 - in.rhoFluid / rhoP), 0.1);
    const Vec3 mean{d[DragRecord::Fx] * perStep, d[DragRecord::Fy] * perStep, d[DragRecord::Fz] * perStep};
    const Vec3 last{d[DragRecord::LastFx], d[DragRecord::LastFy], d[DragRecord::LastFz]};
    // Weighted by the solid fraction of its cell: what the fluid, frozen over the interval,
    // misses of the change (a lone grain in a large cell barely moves the fluid).
    const double solid = 1.0 - fl[FluidRecord::Porosity];
    if (weight > 0.0) r[1] = std::max(r[1], solid * norm(mean - last) / weight);
  }
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size > 1) {
    MPI_Allreduce(MPI_IN_PLACE, r, 5, MPI_DOUBLE, MPI_MAX, comm);
    MPI_Allreduce(MPI_IN_PLACE, &energy, 1, MPI_DOUBLE, MPI_SUM, comm);
  }
  CouplingRates out;
  out.interval = in.interval;
  out.particleCourant = r[0];
  out.forceChange = r[1];
  out.entryTime = -r[2];
  out.tauEff = -r[3];
  out.kineticEnergy = energy;
  out.entryLag = r[4];
  return out;
}

}  // namespace soilcfd
