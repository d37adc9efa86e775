#pragma once
// The exchange at each coupling step, between particles (DEM) and cells (CFD).
//
// DEM -> CFD (mapParticles): locate each particle, share its volume among cells
// (void-fraction model) and give the cells minus the particle's interval-averaged drag and
// its drag coefficient with the same shares, so that
//   sum_cells particleVolume = sum_p V_p            (particles in the fluid)
//   sum_cells force          = sum_p mean drag_p    (momentum is conserved)
// CFD -> DEM (sampleFluid): the fluid velocity, porosity and pressure gradient at each
// particle's centre, frozen for the next sub-cycle: the values of the cell holding it, or,
// with a FluidSampler, the host's interpolation of them to the centre.
//
// Parallel: LIGGGHTS and OpenFOAM decompose the same ranks each by its own rules. A
// particle is handled in place where its DEM rank also holds all the cells it can touch
// (no copy); otherwise it is sent point-to-point to the few ranks whose cells lie within
// the model's reach of it, and its fluid state comes back from the one rank that holds its
// centre. A particle whose shares fall on several ranks takes one more round trip to
// normalise them. Nothing is sized by the global particle count; the only global
// operations per coupling step are two small reductions (a neighbourhood-change flag and
// the conservation check: particle count and volume, which also proves that no particle
// is lost or counted twice, and the count of grains in too fine cells while it is watched).
#include <mpi.h>

#include <vector>

#include "soilcfd/dem_engine.hpp"
#include "soilcfd/locate.hpp"
#include "soilcfd/neighbour_exchange.hpp"
#include "soilcfd/timers.hpp"
#include "soilcfd/void_fraction.hpp"

namespace soilcfd {

// Per-cell results of mapParticles, sized by the local cell count.
struct CellExchange {
  std::vector<double> particleVolume;  // [m^3]
  std::vector<Vec3> force;             // sum of shares x mean drag on particles [N]
  std::vector<double> beta;            // sum of shares x mean beta [kg/s]
  void reset(int nCells);
};

// The fluid state at a point of a cell, interpolated by the host (its mesh has the point
// and face geometry an interpolation needs). Called for each particle on the rank holding
// its centre, with that cell.
class FluidSampler {
 public:
  virtual ~FluidSampler() = default;
  // U (3) [m/s], porosity and grad p (3) [Pa/m] at x in `cell`; gradP is null when the
  // formulation does not need it (model B).
  virtual void sample(int cell, Vec3 x, double* U, double& porosity, double* gradP) const = 0;
};

// Cell fields the CFD side hands back, as contiguous arrays of the local cells.
struct FluidFields {
  const double* U = nullptr;         // 3 per cell, interstitial velocity [m/s]
  const double* porosity = nullptr;  // 1 per cell
  const double* gradP = nullptr;     // 3 per cell [Pa/m], may be null (model B)
  const FluidSampler* sampler = nullptr;  // null: each particle gets its cell's values
};

// What the exchange did, on this rank, since the start.
struct ExchangeTraffic {
  int neighbours = 0;           // current number of neighbour ranks
  int rebuilds = 0;             // times the neighbourhood was recomputed
  long long messages = 0;       // non-empty point-to-point messages sent
  long long doubles = 0;        // doubles sent
  long long inPlace = 0;        // particle-steps handled without leaving their rank
  long long sent = 0;           // particle-steps sent to another rank (copies)
};

// What the exchange did on this rank in the last coupling step (mapParticles then
// sampleFluid; parallel runs only), and the most the protocol may send for its counts: a
// particle sent carries its record and, if several ranks see it, its owner's scale; a
// particle received is answered with its shares (if several ranks see it) and its fluid
// state (if its centre is here). Nothing else travels, so the traffic follows the particles
// near this rank's cut, not the number of ranks or of particles elsewhere.
struct StepTraffic {
  int neighbours = 0;        // neighbour ranks
  long long messages = 0;    // non-empty messages sent (at most one per neighbour in each of
                             // the step's 4 exchanges)
  long long doubles = 0;     // doubles sent
  long long bound = 0;       // the most doubles the protocol may send for these counts
  long long sent = 0;        // particle copies sent
  long long received = 0;    // particle copies received
  long long own = 0;         // this rank's particles
};

// The grain whose porosity averages over the fewest of its diameters (CouplingMap::finestGrain).
struct FinestGrain {
  double ratio = 1e300;    // averaging length / diameter (1e300: no grain in the fluid)
  Vec3 at;                 // its centre [m]
  double diameter = 0.0;   // [m]
  double length = 0.0;     // the averaging length of its cell [m]
};

class CouplingMap {
 public:
  CouplingMap(const CellLocator& locator, const VoidFractionModel& model, MPI_Comm comm);

  void mapParticles(const LocalParticles& local, CellExchange& cells, Timers& timers);
  void sampleFluid(const FluidFields& fields, LocalParticles& local, Timers& timers);

  // Particles whose centre is in the fluid, over all ranks (from the last mapParticles).
  long long particlesInFluid() const { return inFluid_; }
  // Their volume as mapped to the cells, over all ranks [m^3].
  double volumeInCells() const { return volumeInCells_; }
  // Count, at each mapParticles, the grains in the fluid whose cell's averaging length (the
  // model's, from cellSize[cell] of this rank's cells) is less than `minDiameters` of their
  // diameters, within the conservation check's reduction; cellSize null stops it.
  void watchFineCells(const double* cellSize, double minDiameters);
  // Their number over all ranks, from the last mapParticles (0 unless watched).
  long long fineCellGrains() const { return fineCellGrains_; }
  // Over all ranks (collective), while watched: the grain in the fluid with the smallest
  // averaging length in diameters, from the last mapParticles.
  FinestGrain finestGrain() const;
  const ExchangeTraffic& traffic() const { return traffic_; }
  const StepTraffic& lastStep() const { return step_; }

 private:
  // A particle this rank's cells see: one of its own, or one received from a neighbour.
  struct Item {
    int source;      // neighbour index it came from, -1 for this rank's own particle
    int index;       // its index on its DEM rank
    int hint;        // a cell of this rank near it, or -1
    bool multi;      // its shares may fall on several ranks: normalised by its owner
    Vec3 x, force;   // centre; mean drag over the sub-cycle
    double radius, beta;
    int centreCell = -1;
    int shareBegin = 0, shareEnd = 0;
    double share = 0.0;   // sum of its shares on this rank
    double scale = 0.0;   // factor on the shares (0: not in the fluid)
    bool centre = false;  // this rank holds its centre: it reports its fluid state
  };

  void computeReach(const LocalParticles& local);
  void updateNeighbourhood();  // from reach_, which computeReach has just set
  void sortToRanks(const LocalParticles& local);
  void receive();
  void normalise();
  void deposit(CellExchange& cells);
  void checkConservation();
  double reachOf(double radius) const { return model_.reach(radius, locator_) + 1e-12; }
  // The averaging length of the item's centre cell [m] (watchFineCells)
  double averagingLengthAt(const Item& it) const {
    return model_.averagingLength(fineCellSize_[it.centreCell], it.radius);
  }

  const CellLocator& locator_;
  const VoidFractionModel& model_;
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  Box cells_;  // around this rank's cells

  // Neighbourhood: ranks whose cells may see this rank's particles, or the reverse.
  NeighbourExchange exchange_;
  Box recorded_ = Box::none();     // this rank's particles (with their reach), plus a margin
  std::vector<Box> neighbourCells_;
  double margin_ = -1.0;

  const double* fineCellSize_ = nullptr;  // watchFineCells
  double fineCellDiameters_ = 0.0;
  long long fineCellGrains_ = 0;

  std::vector<Item> items_;
  std::vector<int> itemStart_;                  // first item received from neighbour k
  std::vector<std::vector<double>> send_;       // per neighbour
  std::vector<std::vector<int>> sentIndex_;     // per neighbour: local index of each particle sent
  std::vector<double> recv_;
  std::vector<int> recvStart_;
  std::vector<double> norm_;                    // per own particle: sum of shares over ranks
  std::vector<int> centreRank_;                 // per own particle: lowest rank holding its centre
  std::vector<char> multi_;                     // per own particle
  std::vector<char> got_;                       // per own particle: fluid records received
  std::vector<Box> reach_;                      // per own particle: box its shares can reach
  std::vector<CellShare> shares_;
  long long inFluid_ = 0;
  double volumeInCells_ = 0.0;
  double deposited_ = 0.0;  // volume deposited in this rank's cells at the last step
  ExchangeTraffic traffic_;
  StepTraffic step_;
  ExchangeTraffic stepStart_;  // the totals when the step began (traffic_ is up to date
                               // between steps: both phases end by copying the counts)
};

}  // namespace soilcfd
