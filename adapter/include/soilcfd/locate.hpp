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
#include <memory>
#include <string>
#include <vector>

#include "soilcfd/vec3.hpp"

namespace soilcfd {

struct Box {
  Vec3 min, max;
  bool contains(Vec3 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z &&
           p.z <= max.z;
  }
};

class StructuredGridLocator;

class CellLocator {
 public:
  virtual ~CellLocator() = default;
  // The box lattice behind this locator, or null for a general mesh (models that need
  // cell-centre geometry, such as trilinear void fraction, ask for it).
  virtual const StructuredGridLocator* lattice() const { return nullptr; }
  // The cell holding x, or -1 if x is outside the mesh. `hint` is a cell near x (the cell
  // found at the previous coupling step) or -1.
  virtual int locate(Vec3 x, int hint) const = 0;
  virtual const char* name() const = 0;
};

// The mesh as the general locator needs it: faces with their owner/neighbour cells and
// area vectors pointing from owner to neighbour; neighbour -1 on boundary (and processor)
// faces; one bounding box per cell.
struct PolyMesh {
  std::vector<Vec3> faceCentres;
  std::vector<Vec3> faceAreas;
  std::vector<int> owner;
  std::vector<int> neighbour;
  std::vector<Box> cellBoxes;
  std::vector<Vec3> cellCentres;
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

  // Per axis (0, 1, 2 = x, y, z): lower corner, cell size and cell count of the lattice.
  double origin(int axis) const { return axis == 0 ? origin_.x : axis == 1 ? origin_.y : origin_.z; }
  double spacing(int axis) const { return axis == 0 ? spacing_.x : axis == 1 ? spacing_.y : spacing_.z; }
  int n(int axis) const { return axis == 0 ? nx_ : axis == 1 ? ny_ : nz_; }
  int cellAt(int i, int j, int k) const { return cellOfLattice_[i + nx_ * (j + ny_ * k)]; }

  // Recognises a uniform box lattice; returns nullptr for any other mesh.
  static std::unique_ptr<StructuredGridLocator> detect(const PolyMesh& mesh);

 private:
  Vec3 origin_, spacing_;
  int nx_, ny_, nz_;
  std::vector<int> cellOfLattice_;
};

class PolyMeshLocator final : public CellLocator {
 public:
  explicit PolyMeshLocator(const PolyMesh& mesh);
  int locate(Vec3 x, int hint) const override;
  const char* name() const override { return "general"; }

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
};

// Chooses the structured path when the mesh allows it, else the general one.
// `mode` is "auto", "structured" or "general"; "structured" on a mesh that is not a box
// lattice throws ConfigError naming `where`.
std::unique_ptr<CellLocator> makeLocator(const PolyMesh& mesh, const std::string& mode,
                                         const std::string& where);

}  // namespace soilcfd
