#pragma once
// Particle -> cell location.
//
// Two paths behind one interface:
//  - StructuredGridLocator: O(1) arithmetic for meshes that are a uniform box lattice
//    (blockMesh single-block meshes, and their box-shaped parallel pieces), whatever the
//    cell numbering, through a lattice -> cell table.
//  - PolyMeshLocator: any mesh of convex cells given as faces (what OpenFOAM stores). It
//    walks face to face from the cell found last time (particles move a fraction of a cell
//    per coupling step) and falls back to a bin search.
// Both reject points outside the mesh bounding box first, so particles in air above the
// water cost two comparisons.
#include <mpi.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "soilcfd/registry.hpp"
#include "soilcfd/vec3.hpp"

namespace soilcfd {

struct Box {
  Vec3 min, max;
  bool contains(Vec3 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z &&
           p.z <= max.z;
  }
  bool empty() const { return !(min.x <= max.x && min.y <= max.y && min.z <= max.z); }
  bool intersects(const Box& o) const {
    return !empty() && !o.empty() && min.x <= o.max.x && o.min.x <= max.x && min.y <= o.max.y &&
           o.min.y <= max.y && min.z <= o.max.z && o.min.z <= max.z;
  }
  bool containsBox(const Box& o) const { return o.empty() || (contains(o.min) && contains(o.max)); }
  static Box around(Vec3 c, double r) { return {{c.x - r, c.y - r, c.z - r}, {c.x + r, c.y + r, c.z + r}}; }
  static Box none() { return {{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}}; }
  void add(const Box& o) {
    min = {std::fmin(min.x, o.min.x), std::fmin(min.y, o.min.y), std::fmin(min.z, o.min.z)};
    max = {std::fmax(max.x, o.max.x), std::fmax(max.y, o.max.y), std::fmax(max.z, o.max.z)};
  }
};

class StructuredGridLocator;
class CentreBins;  // centre_bins.hpp

class CellLocator {
 public:
  virtual ~CellLocator() = default;
  // The box lattice behind this locator, or null for a general mesh (models that need
  // cell-centre geometry, such as trilinear void fraction, ask for it).
  virtual const StructuredGridLocator* lattice() const { return nullptr; }
  // The cell centres in bins for queries within `radius` of a point, or null if this
  // locator has none (a lattice answers those by arithmetic).
  virtual const CentreBins* centreBins(double /*radius*/) const { return nullptr; }
  // The cell holding x, or -1 if x is outside the mesh. `hint` is a cell near x (the cell
  // found at the previous coupling step) or -1.
  virtual int locate(Vec3 x, int hint) const = 0;
  virtual const char* name() const = 0;
  // Box around this rank's cells (empty box if it has none): where the exchange sends
  // the particles that may touch them.
  virtual Box bounds() const = 0;
};

// The mesh as the general locator needs it: faces with their owner/neighbour cells and
// area vectors pointing from owner to neighbour; neighbour -1 on boundary (and processor)
// faces; one bounding box, centre and volume per cell.
struct PolyMesh {
  std::vector<Vec3> faceCentres;
  std::vector<Vec3> faceAreas;
  std::vector<int> owner;
  std::vector<int> neighbour;
  std::vector<Box> cellBoxes;
  std::vector<Vec3> cellCentres;
  std::vector<double> cellVolumes;  // [m^3]
  int nCells() const { return static_cast<int>(cellBoxes.size()); }
};

class StructuredGridLocator final : public CellLocator {
 public:
  // cellOfLattice[i + nx*(j + ny*k)] is the mesh's cell id of lattice cell (i,j,k).
  StructuredGridLocator(Vec3 origin, Vec3 spacing, int nx, int ny, int nz,
                        std::vector<int> cellOfLattice);
  int locate(Vec3 x, int hint) const override;
  const char* name() const override { return "structured"; }
  const StructuredGridLocator* lattice() const override { return this; }
  Box bounds() const override;

  // In parallel this rank's cells are one box-shaped piece of the whole lattice. Indices,
  // origin and counts below are those of the whole lattice, so that a model spreading a
  // particle over neighbouring cells gives every rank the same shares of it; cellAt is -1
  // for cells of other ranks. `offset` is the piece's first lattice cell per axis.
  void embed(Vec3 globalOrigin, std::array<int, 3> globalCells, std::array<int, 3> offset);

  // Per axis (0, 1, 2 = x, y, z): lower corner, cell size and cell count of the lattice.
  double origin(int axis) const { return origin_[axis]; }
  double spacing(int axis) const { return spacing_[axis]; }
  int n(int axis) const { return n_[axis]; }
  // Inline: the void-fraction models call them for each of a particle's cells
  inline int cellAt(int i, int j, int k) const;
  // True if x lies in the whole lattice (this rank's piece or another's).
  inline bool inLattice(Vec3 x) const;
  // The cells of the 2 x 2 x 2 lattice cells from (i, j, k) up, x fastest, into `cells`;
  // false (and nothing written) unless all eight are this rank's.
  inline bool blockAt(int i, int j, int k, int cells[8]) const;

  // Recognises a uniform box lattice; returns nullptr for any other mesh.
  static std::unique_ptr<StructuredGridLocator> detect(const PolyMesh& mesh);

 private:
  std::array<double, 3> origin_, spacing_;
  std::array<int, 3> n_;                // whole lattice
  std::array<int, 3> offset_{0, 0, 0};  // this rank's piece: first cell and cell count
  std::array<int, 3> piece_;
  std::vector<int> cellOfLattice_;      // over the piece
};

int StructuredGridLocator::cellAt(int i, int j, int k) const {
  i -= offset_[0];
  j -= offset_[1];
  k -= offset_[2];
  if (i < 0 || j < 0 || k < 0 || i >= piece_[0] || j >= piece_[1] || k >= piece_[2]) return -1;
  return cellOfLattice_[i + piece_[0] * (j + piece_[1] * k)];
}

bool StructuredGridLocator::inLattice(Vec3 x) const {
  const double c[3] = {x.x, x.y, x.z};
  for (int a = 0; a < 3; ++a) {
    const double f = (c[a] - origin_[a]) / spacing_[a];
    if (!(f >= 0.0 && f < n_[a])) return false;  // also rejects NaN
  }
  return true;
}

bool StructuredGridLocator::blockAt(int i, int j, int k, int cells[8]) const {
  i -= offset_[0];
  j -= offset_[1];
  k -= offset_[2];
  if (i < 0 || j < 0 || k < 0 || i + 1 >= piece_[0] || j + 1 >= piece_[1] || k + 1 >= piece_[2]) return false;
  const int row = piece_[0], layer = piece_[0] * piece_[1];
  const int* t = cellOfLattice_.data() + i + row * (j + piece_[1] * k);
  cells[0] = t[0];
  cells[1] = t[1];
  cells[2] = t[row];
  cells[3] = t[row + 1];
  cells[4] = t[layer];
  cells[5] = t[layer + 1];
  cells[6] = t[layer + row];
  cells[7] = t[layer + row + 1];
  return true;
}

class PolyMeshLocator final : public CellLocator {
 public:
  explicit PolyMeshLocator(const PolyMesh& mesh);
  ~PolyMeshLocator() override;
  int locate(Vec3 x, int hint) const override;
  const char* name() const override { return "general"; }
  Box bounds() const override { return bounds_; }
  // Built on first use for the radius asked (the void-fraction model's, fixed for a run),
  // so that its bins fit that radius; null if the mesh came without cell volumes.
  const CentreBins* centreBins(double radius) const override;

  bool inside(Vec3 x, int cell) const;

 private:
  // Signed distance of x beyond the most violated face of `cell` (<= 0 inside), and that face.
  double worstFace(Vec3 x, int cell, int& face) const;
  int searchBins(Vec3 x) const;

  std::vector<Vec3> faceCentres_, faceNormals_;  // unit normals, owner -> neighbour
  std::vector<int> owner_, neighbour_;
  std::vector<int> cellFaceStart_, cellFaces_;    // CSR: faces of each cell
  std::vector<Box> cellBoxes_;
  Box bounds_;
  int nbx_ = 1, nby_ = 1, nbz_ = 1;
  Vec3 binSize_;
  std::vector<int> binStart_, binCells_;          // CSR: candidate cells of each bin
  double tolerance_ = 0.0;
  std::vector<Vec3> cellCentres_;
  std::vector<double> cellVolumes_;
  mutable std::unique_ptr<CentreBins> centreBins_;
};

// The locators by name (couplingProperties: locate), made from the mesh on `comm`:
//   auto        structured when the mesh allows it, else general
//   structured  a mesh that is not a box lattice throws ConfigError naming `where`
//   general     the face walk
// In parallel (`comm` of more than one rank) auto and structured are collective (every rank
// asks for the same one): structured only if every rank's piece is a box lattice and
// together they tile one lattice (decomposePar's simple and hierarchical methods on a
// one-block mesh), which each piece then knows.
using LocatorRegistry = Registry<std::unique_ptr<CellLocator>, const PolyMesh&, MPI_Comm>;
extern template class Registry<std::unique_ptr<CellLocator>, const PolyMesh&, MPI_Comm>;  // registries.cpp

// LocatorRegistry::instance().create(mode, where, mesh, comm)
std::unique_ptr<CellLocator> makeLocator(const PolyMesh& mesh, const std::string& mode,
                                         const std::string& where, MPI_Comm comm = MPI_COMM_SELF);

}  // namespace soilcfd
