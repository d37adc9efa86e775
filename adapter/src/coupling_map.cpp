#include "soilcfd/coupling_map.hpp"

#include <algorithm>
#include <cstring>

#include "soilcfd/buoyancy.hpp"

namespace soilcfd {
namespace {

// What one particle carries to the CFD side.
struct Record {
  enum : int { X, Y, Z, Radius, Fx, Fy, Fz, Beta, HintRank, HintCell, size };
};

}  // namespace

void CellExchange::reset(int nCells) {
  particleVolume.assign(nCells, 0.0);
  force.assign(nCells, Vec3{});
  beta.assign(nCells, 0.0);
}

CouplingMap::CouplingMap(const CellLocator& locator, const VoidFractionModel& model, MPI_Comm comm)
    : locator_(locator), model_(model), comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

void CouplingMap::mapParticles(const LocalParticles& local, CellExchange& cells, Timers& timers) {
  const double perStep = local.stepsAccumulated > 0 ? 1.0 / local.stepsAccumulated : 0.0;
  const double* rec = nullptr;  // Record-layout view of the particles seen here
  {
    Timers::Scope t(timers, Phase::Exchange);
    std::vector<double>& mine = size_ == 1 ? gathered_ : sendBuffer_;
    mine.resize(static_cast<std::size_t>(local.count) * Record::size);
    for (int i = 0; i < local.count; ++i) {
      double* r = &mine[static_cast<std::size_t>(i) * Record::size];
      std::memcpy(r, local.x + 3 * i, 3 * sizeof(double));
      r[Record::Radius] = local.radius[i];
      for (int k = 0; k < 4; ++k) r[Record::Fx + k] = local.drag[DragRecord::size * i + k] * perStep;
      r[Record::HintRank] = local.fluid[FluidRecord::size * i + FluidRecord::CellRank];
      r[Record::HintCell] = local.fluid[FluidRecord::size * i + FluidRecord::Cell];
    }
    if (size_ == 1) {
      total_ = local.count;
      localOffset_ = 0;
    } else {
      counts_.assign(size_, 0);
      displs_.assign(size_, 0);
      int n = local.count * Record::size;
      MPI_Allgather(&n, 1, MPI_INT, counts_.data(), 1, MPI_INT, comm_);
      for (int p = 1; p < size_; ++p) displs_[p] = displs_[p - 1] + counts_[p - 1];
      const int all = displs_[size_ - 1] + counts_[size_ - 1];
      gathered_.resize(all);
      MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, gathered_.data(), counts_.data(), displs_.data(),
                     MPI_DOUBLE, comm_);
      total_ = all / Record::size;
      localOffset_ = displs_[rank_] / Record::size;
    }
    rec = gathered_.data();
  }

  {
    Timers::Scope t(timers, Phase::Locate);
    centreCell_.resize(total_);
    for (int i = 0; i < total_; ++i) {
      const double* r = rec + static_cast<std::size_t>(i) * Record::size;
      const int hint = static_cast<int>(r[Record::HintRank]) == rank_ + 1
                           ? static_cast<int>(r[Record::HintCell]) - 1 : -1;
      centreCell_[i] = locator_.locate(load3(r), hint);
    }
  }

  std::vector<double>& norm = norm_;  // per particle: insideShare, centre found
  norm.assign(2 * static_cast<std::size_t>(total_), 0.0);
  {
    Timers::Scope t(timers, Phase::VoidFraction);
    shares_.clear();
    shareStart_.assign(total_ + 1, 0);
    for (int i = 0; i < total_; ++i) {
      const double* r = rec + static_cast<std::size_t>(i) * Record::size;
      norm[2 * i] = model_.distribute(load3(r), r[Record::Radius], centreCell_[i], locator_, shares_);
      norm[2 * i + 1] = centreCell_[i] >= 0 ? 1.0 : 0.0;
      shareStart_[i + 1] = static_cast<int>(shares_.size());
    }
  }
  if (size_ > 1) {
    // A particle's pieces may sit on several ranks: normalise with the global sums.
    Timers::Scope t(timers, Phase::Exchange);
    MPI_Allreduce(MPI_IN_PLACE, norm.data(), static_cast<int>(norm.size()), MPI_DOUBLE, MPI_SUM, comm_);
  }

  {
    Timers::Scope t(timers, Phase::Forces);
    inFluid_ = 0;
    for (int i = 0; i < total_; ++i) {
      if (norm[2 * i + 1] < 0.5 || norm[2 * i] <= 0.0) continue;  // centre not in the fluid
      ++inFluid_;
      const double* r = rec + static_cast<std::size_t>(i) * Record::size;
      const double scale = 1.0 / norm[2 * i];
      const double volume = sphereVolume(2.0 * r[Record::Radius]);
      const Vec3 f{r[Record::Fx], r[Record::Fy], r[Record::Fz]};
      for (int k = shareStart_[i]; k < shareStart_[i + 1]; ++k) {
        const int c = shares_[k].cell;
        const double w = shares_[k].share * scale;
        cells.particleVolume[c] += w * volume;
        cells.force[c] = cells.force[c] + w * f;
        cells.beta[c] += w * r[Record::Beta];
      }
    }
  }
}

void CouplingMap::sampleFluid(const FluidFields& fields, LocalParticles& local, Timers& timers) {
  Timers::Scope t(timers, Phase::Exchange);
  const int width = FluidRecord::size;
  std::vector<double>& all = sendBuffer_;
  double* out = local.fluid;
  if (size_ > 1) {
    all.assign(static_cast<std::size_t>(total_) * width, 0.0);
    out = all.data();
  }
  for (int i = 0; i < total_; ++i) {
    double* s = out + static_cast<std::size_t>(i) * width;
    const int c = centreCell_[i];
    if (c < 0) {
      if (size_ == 1) std::fill(s, s + width, 0.0);
      continue;
    }
    std::memcpy(s + FluidRecord::Ux, fields.U + 3 * c, 3 * sizeof(double));
    s[FluidRecord::Porosity] = fields.porosity[c];
    if (fields.gradP) std::memcpy(s + FluidRecord::GradPx, fields.gradP + 3 * c, 3 * sizeof(double));
    else s[FluidRecord::GradPx] = s[FluidRecord::GradPy] = s[FluidRecord::GradPz] = 0.0;
    s[FluidRecord::CellRank] = rank_ + 1;
    s[FluidRecord::Cell] = c + 1;
  }
  if (size_ > 1) {
    // Exactly one rank holds each centre, so a sum delivers its record unchanged.
    MPI_Allreduce(MPI_IN_PLACE, all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM, comm_);
    std::memcpy(local.fluid, all.data() + static_cast<std::size_t>(localOffset_) * width,
                static_cast<std::size_t>(local.count) * width * sizeof(double));
  }
}

}  // namespace soilcfd
