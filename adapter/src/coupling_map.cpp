#include "soilcfd/coupling_map.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "soilcfd/buoyancy.hpp"

namespace soilcfd {
namespace {

// A particle sent to a neighbour.
struct Sent {
  enum : int { Index, X, Y, Z, Radius, Fx, Fy, Fz, Beta, Hint, Multi, size };
};
// Reply about a multi-rank particle: its position in the block, shares here, centre here.
struct Reply {
  enum : int { Position, Share, Centre, size };
};
// Owner's answer: position, factor on the shares, whether the receiver reports the centre.
struct Scale {
  enum : int { Position, Factor, Centre, size };
};

}  // namespace

void CellExchange::reset(int nCells) {
  particleVolume.assign(nCells, 0.0);
  force.assign(nCells, Vec3{});
  beta.assign(nCells, 0.0);
}

CouplingMap::CouplingMap(const CellLocator& locator, const VoidFractionModel& model, MPI_Comm comm)
    : locator_(locator), model_(model), comm_(comm), cells_(locator.bounds()), exchange_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

// Where each own particle's shares can go: its centre plus the model's reach.
void CouplingMap::computeReach(const LocalParticles& local) {
  reach_.resize(local.count);
  for (int i = 0; i < local.count; ++i) reach_[i] = Box::around(load3(local.x + 3 * i), reachOf(local.radius[i]));
}

// The neighbourhood is recomputed only when this rank's particles (with their reach) leave
// the box recorded last time, on any rank: one flag reduced per step, and then one gather
// of two boxes per rank.
void CouplingMap::updateNeighbourhood() {
  Box mine = Box::none();
  for (const Box& b : reach_) mine.add(b);
  int change = (margin_ < 0 || !recorded_.containsBox(mine)) ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &change, 1, MPI_INT, MPI_MAX, comm_);
  if (!change) return;

  std::vector<double> table(12 * static_cast<std::size_t>(size_));
  if (margin_ < 0) {
    // First call: a twentieth of the whole mesh's diagonal lets particles wander a while.
    double box[6] = {cells_.min.x, cells_.min.y, cells_.min.z, -cells_.max.x, -cells_.max.y, -cells_.max.z};
    if (cells_.empty()) std::fill(box, box + 6, 1e300);
    MPI_Allreduce(MPI_IN_PLACE, box, 6, MPI_DOUBLE, MPI_MIN, comm_);
    const Vec3 L{-box[3] - box[0], -box[4] - box[1], -box[5] - box[2]};
    margin_ = 0.05 * norm(L);
  }
  recorded_ = mine;
  if (!mine.empty()) {
    const double m = margin_;
    recorded_.min = recorded_.min - Vec3{m, m, m};
    recorded_.max = recorded_.max + Vec3{m, m, m};
  }
  double mineRow[12] = {recorded_.min.x, recorded_.min.y, recorded_.min.z, recorded_.max.x, recorded_.max.y,
                        recorded_.max.z, cells_.min.x, cells_.min.y, cells_.min.z, cells_.max.x, cells_.max.y,
                        cells_.max.z};
  MPI_Allgather(mineRow, 12, MPI_DOUBLE, table.data(), 12, MPI_DOUBLE, comm_);
  auto boxAt = [&](int r, int first) {
    const double* t = &table[12 * static_cast<std::size_t>(r) + first];
    return Box{{t[0], t[1], t[2]}, {t[3], t[4], t[5]}};
  };
  std::vector<int> ranks;
  neighbourCells_.clear();
  for (int r = 0; r < size_; ++r) {
    if (r == rank_) continue;
    if (recorded_.intersects(boxAt(r, 6)) || boxAt(r, 0).intersects(cells_)) ranks.push_back(r);
  }
  exchange_.setNeighbours(ranks);
  for (int r : exchange_.neighbours()) neighbourCells_.push_back(boxAt(r, 6));
  ++traffic_.rebuilds;
  traffic_.neighbours = exchange_.count();
}

// Each own particle goes to the ranks whose cells lie within its reach: kept here (no
// copy) if this rank is one of them, packed for each neighbour that is.
void CouplingMap::sortToRanks(const LocalParticles& local) {
  const int nb = exchange_.count();
  const double perStep = local.stepsAccumulated > 0 ? 1.0 / local.stepsAccumulated : 0.0;
  send_.resize(nb);
  sentIndex_.resize(nb);
  for (int k = 0; k < nb; ++k) {
    send_[k].clear();
    sentIndex_[k].clear();
  }
  items_.clear();
  norm_.assign(local.count, 0.0);
  centreRank_.assign(local.count, INT_MAX);
  multi_.assign(local.count, 0);
  std::vector<int> targets;
  for (int i = 0; i < local.count; ++i) {
    const Vec3 x = load3(local.x + 3 * i);
    const Box& reach = reach_[i];
    const bool here = cells_.intersects(reach);
    targets.clear();
    for (int k = 0; k < nb; ++k)
      if (neighbourCells_[k].intersects(reach)) targets.push_back(k);
    const bool multi = (here ? 1 : 0) + targets.size() > 1;
    multi_[i] = multi;
    const double* fl = local.fluid + static_cast<std::size_t>(FluidRecord::size) * i;
    const int hintRank = static_cast<int>(fl[FluidRecord::CellRank]) - 1;
    const int hintCell = static_cast<int>(fl[FluidRecord::Cell]) - 1;
    const double* d = local.drag + static_cast<std::size_t>(DragRecord::size) * i;
    const Vec3 f{d[DragRecord::Fx] * perStep, d[DragRecord::Fy] * perStep, d[DragRecord::Fz] * perStep};
    const double beta = d[DragRecord::Beta] * perStep;
    if (here) {
      items_.push_back({-1, i, hintRank == rank_ ? hintCell : -1, multi, x, f, local.radius[i], beta});
      ++traffic_.inPlace;
    }
    for (int k : targets) {
      const int r = exchange_.neighbours()[k];
      const double rec[Sent::size] = {double(i), x.x, x.y, x.z, local.radius[i], f.x, f.y, f.z, beta,
                                      double(hintRank == r ? hintCell : -1), multi ? 1.0 : 0.0};
      send_[k].insert(send_[k].end(), rec, rec + Sent::size);
      sentIndex_[k].push_back(i);
      ++traffic_.sent;
    }
  }
}

void CouplingMap::receive() {
  const int nb = exchange_.count();
  itemStart_.assign(nb + 1, static_cast<int>(items_.size()));
  if (size_ == 1) return;
  exchange_.exchange(send_, recv_, recvStart_);
  for (int k = 0; k < nb; ++k) {
    itemStart_[k] = static_cast<int>(items_.size());
    for (int p = recvStart_[k]; p < recvStart_[k + 1]; p += Sent::size) {
      const double* r = &recv_[p];
      items_.push_back({k, static_cast<int>(r[Sent::Index]), static_cast<int>(r[Sent::Hint]), r[Sent::Multi] > 0.5,
                        {r[Sent::X], r[Sent::Y], r[Sent::Z]}, {r[Sent::Fx], r[Sent::Fy], r[Sent::Fz]},
                        r[Sent::Radius], r[Sent::Beta]});
    }
  }
  itemStart_[nb] = static_cast<int>(items_.size());
}

// A particle seen by one rank only is normalised there. For one seen by several, they
// report their share sums and whether they hold the centre; its owner adds them up and
// answers each with the factor and which one (the lowest rank) reports the fluid state.
void CouplingMap::normalise() {
  for (Item& it : items_) {
    if (it.multi) continue;
    it.centre = it.centreCell >= 0;
    it.scale = it.centre && it.share > 0.0 ? 1.0 / it.share : 0.0;
  }
  if (size_ == 1) return;
  const int nb = exchange_.count();
  for (Item& it : items_)
    if (it.multi && it.source < 0) {
      norm_[it.index] += it.share;
      if (it.centreCell >= 0) centreRank_[it.index] = std::min(centreRank_[it.index], rank_);
    }
  for (int k = 0; k < nb; ++k) {
    send_[k].clear();
    for (int n = itemStart_[k]; n < itemStart_[k + 1]; ++n) {
      const Item& it = items_[n];
      if (!it.multi) continue;
      const double rec[Reply::size] = {double(n - itemStart_[k]), it.share, it.centreCell >= 0 ? 1.0 : 0.0};
      send_[k].insert(send_[k].end(), rec, rec + Reply::size);
    }
  }
  exchange_.exchange(send_, recv_, recvStart_);
  for (int k = 0; k < nb; ++k)
    for (int p = recvStart_[k]; p < recvStart_[k + 1]; p += Reply::size) {
      const int i = sentIndex_[k][static_cast<int>(recv_[p + Reply::Position])];
      norm_[i] += recv_[p + Reply::Share];
      if (recv_[p + Reply::Centre] > 0.5) centreRank_[i] = std::min(centreRank_[i], exchange_.neighbours()[k]);
    }
  auto factor = [&](int i) { return centreRank_[i] != INT_MAX && norm_[i] > 0.0 ? 1.0 / norm_[i] : 0.0; };
  for (int k = 0; k < nb; ++k) {
    send_[k].clear();
    for (std::size_t j = 0; j < sentIndex_[k].size(); ++j) {
      const int i = sentIndex_[k][j];
      if (!multi_[i]) continue;
      const double rec[Scale::size] = {double(j), factor(i), centreRank_[i] == exchange_.neighbours()[k] ? 1.0 : 0.0};
      send_[k].insert(send_[k].end(), rec, rec + Scale::size);
    }
  }
  for (Item& it : items_)
    if (it.multi && it.source < 0) {
      it.scale = factor(it.index);
      it.centre = centreRank_[it.index] == rank_;
    }
  exchange_.exchange(send_, recv_, recvStart_);
  for (int k = 0; k < nb; ++k)
    for (int p = recvStart_[k]; p < recvStart_[k + 1]; p += Scale::size) {
      Item& it = items_[itemStart_[k] + static_cast<int>(recv_[p + Scale::Position])];
      it.scale = recv_[p + Scale::Factor];
      it.centre = recv_[p + Scale::Centre] > 0.5;
    }
}

void CouplingMap::deposit(CellExchange& cells) {
  deposited_ = 0.0;
  for (const Item& it : items_) {
    if (it.scale <= 0.0) continue;
    const double volume = sphereVolume(2.0 * it.radius);
    for (int k = it.shareBegin; k < it.shareEnd; ++k) {
      const int c = shares_[k].cell;
      const double w = shares_[k].share * it.scale;
      cells.particleVolume[c] += w * volume;
      deposited_ += w * volume;
      cells.force[c] = cells.force[c] + w * it.force;
      cells.beta[c] += w * it.beta;
    }
  }
}

// Every particle in the fluid is counted once (by the rank holding its centre) and its
// volume reaches the cells exactly once, whatever the ranks: checked every step.
// The volume in the cells is summed as it is deposited, so that cells without particles
// cost nothing here (bench/coupling_costs.sh, empty_cells).
void CouplingMap::checkConservation() {
  // particles in fluid, their volume, volume in cells, those in too fine cells (watchFineCells)
  double sums[4] = {0.0, 0.0, deposited_, 0.0};
  for (const Item& it : items_)
    if (it.centre && it.scale > 0.0) {
      sums[0] += 1.0;
      sums[1] += sphereVolume(2.0 * it.radius);
      if (fineCellSize_ && averagingLengthAt(it) < fineCellDiameters_ * 2.0 * it.radius) sums[3] += 1.0;
    }
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, sums, 4, MPI_DOUBLE, MPI_SUM, comm_);
  inFluid_ = std::llround(sums[0]);
  fineCellGrains_ = std::llround(sums[3]);
  volumeInCells_ = sums[2];
  if (std::abs(sums[2] - sums[1]) > 1e-9 * std::max(sums[1], 1e-300))
    throw std::runtime_error("coupling exchange: particle volume in the cells " + std::to_string(sums[2]) +
                             " m^3 differs from that of the " + std::to_string(inFluid_) +
                             " particles in the fluid, " + std::to_string(sums[1]) +
                             " m^3: a particle was lost or counted twice");
}

void CouplingMap::watchFineCells(const double* cellSize, double minDiameters) {
  fineCellSize_ = cellSize;
  fineCellDiameters_ = minDiameters;
  fineCellGrains_ = 0;
}

FinestGrain CouplingMap::finestGrain() const {
  FinestGrain finest;
  for (const Item& it : items_) {
    if (!it.centre || it.scale <= 0.0) continue;
    const double length = averagingLengthAt(it);
    const double ratio = length / (2.0 * it.radius);
    if (ratio < finest.ratio) finest = {ratio, it.x, 2.0 * it.radius, length};
  }
  if (size_ > 1) {
    struct RatioOnRank {
      double ratio;
      int rank;
    } mine{finest.ratio, rank_}, least;
    MPI_Allreduce(&mine, &least, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm_);
    double row[5] = {finest.at.x, finest.at.y, finest.at.z, finest.diameter, finest.length};
    MPI_Bcast(row, 5, MPI_DOUBLE, least.rank, comm_);
    finest = {least.ratio, {row[0], row[1], row[2]}, row[3], row[4]};
  }
  return finest;
}

void CouplingMap::mapParticles(const LocalParticles& local, CellExchange& cells, Timers& timers) {
  {
    Timers::Scope t(timers, Phase::Exchange);
    stepStart_ = traffic_;
    computeReach(local);
    if (size_ > 1) updateNeighbourhood();
    sortToRanks(local);
    receive();
    step_.own = local.count;
    step_.sent = traffic_.sent - stepStart_.sent;
    step_.received = static_cast<long long>(items_.size()) - (traffic_.inPlace - stepStart_.inPlace);
  }
  {
    Timers::Scope t(timers, Phase::Locate);
    for (Item& it : items_) it.centreCell = locator_.locate(it.x, it.hint);
  }
  {
    Timers::Scope t(timers, Phase::VoidFraction);
    shares_.clear();
    for (Item& it : items_) {
      it.shareBegin = static_cast<int>(shares_.size());
      it.share = model_.distribute(it.x, it.radius, it.centreCell, locator_, shares_);
      it.shareEnd = static_cast<int>(shares_.size());
    }
  }
  {
    Timers::Scope t(timers, Phase::Exchange);
    normalise();
  }
  {
    Timers::Scope t(timers, Phase::Forces);
    deposit(cells);
    checkConservation();
  }
  traffic_.messages = exchange_.messagesSent();
  traffic_.doubles = exchange_.doublesSent();
}

void CouplingMap::sampleFluid(const FluidFields& fields, LocalParticles& local, Timers& timers) {
  Timers::Scope t(timers, Phase::Exchange);
  const int width = FluidRecord::size;
  std::fill(local.fluid, local.fluid + static_cast<std::size_t>(width) * local.count, 0.0);
  got_.assign(local.count, 0);
  const int nb = exchange_.count();
  for (int k = 0; k < nb; ++k) send_[k].clear();
  double rec[1 + FluidRecord::size];
  for (const Item& it : items_) {
    if (!it.centre) continue;
    const int c = it.centreCell;
    double* s = rec + 1;
    rec[0] = it.index;
    s[FluidRecord::GradPx] = s[FluidRecord::GradPy] = s[FluidRecord::GradPz] = 0.0;
    if (fields.sampler) {
      fields.sampler->sample(c, it.x, s + FluidRecord::Ux, s[FluidRecord::Porosity],
                             fields.gradP ? s + FluidRecord::GradPx : nullptr);
    } else {
      std::memcpy(s + FluidRecord::Ux, fields.U + 3 * c, 3 * sizeof(double));
      s[FluidRecord::Porosity] = fields.porosity[c];
      if (fields.gradP) std::memcpy(s + FluidRecord::GradPx, fields.gradP + 3 * c, 3 * sizeof(double));
    }
    s[FluidRecord::CellRank] = rank_ + 1;
    s[FluidRecord::Cell] = c + 1;
    if (it.source < 0) {
      std::memcpy(local.fluid + static_cast<std::size_t>(width) * it.index, s, width * sizeof(double));
      ++got_[it.index];
    } else {
      send_[it.source].insert(send_[it.source].end(), rec, rec + 1 + width);
    }
  }
  if (size_ > 1) {
    exchange_.exchange(send_, recv_, recvStart_);
    for (std::size_t p = 0; p < recv_.size(); p += 1 + width) {
      const int i = static_cast<int>(recv_[p]);
      if (i < 0 || i >= local.count || got_[i]++)
        throw std::runtime_error("coupling exchange: particle " + std::to_string(i) +
                                 " got its fluid state twice or does not exist here");
      std::memcpy(local.fluid + static_cast<std::size_t>(width) * i, &recv_[p + 1], width * sizeof(double));
    }
    traffic_.messages = exchange_.messagesSent();
    traffic_.doubles = exchange_.doublesSent();
    step_.neighbours = nb;
    step_.messages = traffic_.messages - stepStart_.messages;
    step_.doubles = traffic_.doubles - stepStart_.doubles;
    step_.bound = step_.sent * (Sent::size + Scale::size) + step_.received * (Reply::size + 1 + FluidRecord::size);
  }
}

}  // namespace soilcfd
