#include "soilcfd/locate.hpp"

#include <algorithm>
#include <cmath>

#include "soilcfd/centre_bins.hpp"
#include "soilcfd/errors.hpp"

namespace soilcfd {

// ---------------------------------------------------------------- structured

StructuredGridLocator::StructuredGridLocator(Vec3 origin, Vec3 spacing, int nx, int ny, int nz,
                                             std::vector<int> cellOfLattice)
    : origin_{origin.x, origin.y, origin.z}, spacing_{spacing.x, spacing.y, spacing.z},
      n_{nx, ny, nz}, piece_{nx, ny, nz}, cellOfLattice_(std::move(cellOfLattice)) {}

void StructuredGridLocator::embed(Vec3 globalOrigin, std::array<int, 3> globalCells,
                                  std::array<int, 3> offset) {
  origin_ = {globalOrigin.x, globalOrigin.y, globalOrigin.z};
  n_ = globalCells;
  offset_ = offset;
}

int StructuredGridLocator::locate(Vec3 x, int /*hint*/) const {
  if (!inLattice(x)) return -1;
  return cellAt(static_cast<int>((x.x - origin_[0]) / spacing_[0]),
                static_cast<int>((x.y - origin_[1]) / spacing_[1]),
                static_cast<int>((x.z - origin_[2]) / spacing_[2]));
}

Box StructuredGridLocator::bounds() const {
  Box b;
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = origin_[a] + offset_[a] * spacing_[a];
    hi[a] = origin_[a] + (offset_[a] + piece_[a]) * spacing_[a];
  }
  b.min = {lo[0], lo[1], lo[2]};
  b.max = {hi[0], hi[1], hi[2]};
  return b;
}

std::unique_ptr<StructuredGridLocator> StructuredGridLocator::detect(const PolyMesh& mesh) {
  const int n = mesh.nCells();
  if (n == 0) return nullptr;
  Box all = mesh.cellBoxes[0];
  for (const Box& b : mesh.cellBoxes) {
    all.min = {std::min(all.min.x, b.min.x), std::min(all.min.y, b.min.y), std::min(all.min.z, b.min.z)};
    all.max = {std::max(all.max.x, b.max.x), std::max(all.max.y, b.max.y), std::max(all.max.z, b.max.z)};
  }
  const Vec3 h = mesh.cellBoxes[0].max - mesh.cellBoxes[0].min;
  if (!(h.x > 0 && h.y > 0 && h.z > 0)) return nullptr;
  const Vec3 L = all.max - all.min;
  const int nx = static_cast<int>(std::lround(L.x / h.x));
  const int ny = static_cast<int>(std::lround(L.y / h.y));
  const int nz = static_cast<int>(std::lround(L.z / h.z));
  if (static_cast<long long>(nx) * ny * nz != n) return nullptr;
  const Vec3 spacing{L.x / nx, L.y / ny, L.z / nz};
  const double tol = 1e-6;
  std::vector<int> table(n, -1);
  for (int c = 0; c < n; ++c) {
    const Box& b = mesh.cellBoxes[c];
    const Vec3 size = b.max - b.min;
    // Every cell must be one lattice box: same size, corners on the lattice.
    if (std::abs(size.x - spacing.x) > tol * spacing.x || std::abs(size.y - spacing.y) > tol * spacing.y ||
        std::abs(size.z - spacing.z) > tol * spacing.z)
      return nullptr;
    const double fi = (b.min.x - all.min.x) / spacing.x, fj = (b.min.y - all.min.y) / spacing.y,
                 fk = (b.min.z - all.min.z) / spacing.z;
    const long i = std::lround(fi), j = std::lround(fj), k = std::lround(fk);
    if (std::abs(fi - i) > tol || std::abs(fj - j) > tol || std::abs(fk - k) > tol) return nullptr;
    int& slot = table[i + nx * (j + ny * k)];
    if (slot != -1) return nullptr;
    slot = c;
  }
  return std::make_unique<StructuredGridLocator>(all.min, spacing, nx, ny, nz, std::move(table));
}

// ---------------------------------------------------------------- general

PolyMeshLocator::PolyMeshLocator(const PolyMesh& mesh)
    : faceCentres_(mesh.faceCentres), owner_(mesh.owner), neighbour_(mesh.neighbour),
      cellBoxes_(mesh.cellBoxes), cellCentres_(mesh.cellCentres), cellVolumes_(mesh.cellVolumes) {
  const int nFaces = static_cast<int>(mesh.faceAreas.size());
  const int nCells = mesh.nCells();
  faceNormals_.resize(nFaces);
  for (int f = 0; f < nFaces; ++f) faceNormals_[f] = (1.0 / norm(mesh.faceAreas[f])) * mesh.faceAreas[f];

  // Faces of each cell (compressed rows).
  std::vector<int> count(nCells + 1, 0);
  for (int f = 0; f < nFaces; ++f) {
    ++count[owner_[f] + 1];
    if (neighbour_[f] >= 0) ++count[neighbour_[f] + 1];
  }
  for (int c = 0; c < nCells; ++c) count[c + 1] += count[c];
  cellFaceStart_ = count;
  cellFaces_.resize(count[nCells]);
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (int f = 0; f < nFaces; ++f) {
    cellFaces_[fill[owner_[f]]++] = f;
    if (neighbour_[f] >= 0) cellFaces_[fill[neighbour_[f]]++] = f;
  }

  // Bounding box and bins of roughly one cell each.
  bounds_ = cellBoxes_.empty() ? Box{} : cellBoxes_[0];
  for (const Box& b : cellBoxes_) {
    bounds_.min = {std::min(bounds_.min.x, b.min.x), std::min(bounds_.min.y, b.min.y), std::min(bounds_.min.z, b.min.z)};
    bounds_.max = {std::max(bounds_.max.x, b.max.x), std::max(bounds_.max.y, b.max.y), std::max(bounds_.max.z, b.max.z)};
  }
  const Vec3 L = bounds_.max - bounds_.min;
  const double diag = norm(L);
  tolerance_ = 1e-10 * diag;
  const double binEdge = std::cbrt(std::max(L.x * L.y * L.z, 1e-300) / std::max(nCells, 1));
  auto bins = [&](double len) { return std::max(1, std::min(256, static_cast<int>(len / binEdge) + 1)); };
  nbx_ = bins(L.x); nby_ = bins(L.y); nbz_ = bins(L.z);
  binSize_ = {std::max(L.x, 1e-300) / nbx_, std::max(L.y, 1e-300) / nby_, std::max(L.z, 1e-300) / nbz_};
  auto binRange = [&](double lo, double hi, double o, double s, int nb, int& a, int& b) {
    a = std::clamp(static_cast<int>((lo - o) / s), 0, nb - 1);
    b = std::clamp(static_cast<int>((hi - o) / s), 0, nb - 1);
  };
  const int nBins = nbx_ * nby_ * nbz_;
  std::vector<std::vector<int>> lists(nBins);
  for (int c = 0; c < nCells; ++c) {
    const Box& b = cellBoxes_[c];
    int i0, i1, j0, j1, k0, k1;
    binRange(b.min.x, b.max.x, bounds_.min.x, binSize_.x, nbx_, i0, i1);
    binRange(b.min.y, b.max.y, bounds_.min.y, binSize_.y, nby_, j0, j1);
    binRange(b.min.z, b.max.z, bounds_.min.z, binSize_.z, nbz_, k0, k1);
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) lists[i + nbx_ * (j + nby_ * k)].push_back(c);
  }
  binStart_.assign(nBins + 1, 0);
  for (int b = 0; b < nBins; ++b) binStart_[b + 1] = binStart_[b] + static_cast<int>(lists[b].size());
  binCells_.reserve(binStart_[nBins]);
  for (const auto& l : lists) binCells_.insert(binCells_.end(), l.begin(), l.end());
}

PolyMeshLocator::~PolyMeshLocator() = default;

const CentreBins* PolyMeshLocator::centreBins(double radius) const {
  const std::size_t n = cellBoxes_.size();
  if (cellCentres_.size() != n || cellVolumes_.size() != n) return nullptr;
  if (!centreBins_ || centreBins_->radius() != radius)
    centreBins_ = std::make_unique<CentreBins>(cellCentres_, cellVolumes_, radius);
  return centreBins_.get();
}

double PolyMeshLocator::worstFace(Vec3 x, int cell, int& face) const {
  double worst = -1e300;
  face = -1;
  for (int k = cellFaceStart_[cell]; k < cellFaceStart_[cell + 1]; ++k) {
    const int f = cellFaces_[k];
    double s = dot(x - faceCentres_[f], faceNormals_[f]);  // > 0 beyond the face (owner side)
    if (owner_[f] != cell) s = -s;
    if (s > worst) { worst = s; face = f; }
  }
  return worst;
}

bool PolyMeshLocator::inside(Vec3 x, int cell) const {
  int face;
  return worstFace(x, cell, face) <= tolerance_;
}

int PolyMeshLocator::searchBins(Vec3 x) const {
  const int i = std::min(static_cast<int>((x.x - bounds_.min.x) / binSize_.x), nbx_ - 1);
  const int j = std::min(static_cast<int>((x.y - bounds_.min.y) / binSize_.y), nby_ - 1);
  const int k = std::min(static_cast<int>((x.z - bounds_.min.z) / binSize_.z), nbz_ - 1);
  const int b = i + nbx_ * (j + nby_ * k);
  for (int n = binStart_[b]; n < binStart_[b + 1]; ++n) {
    const int c = binCells_[n];
    if (cellBoxes_[c].contains(x) && inside(x, c)) return c;
  }
  return -1;
}

int PolyMeshLocator::locate(Vec3 x, int hint) const {
  if (!bounds_.contains(x)) return -1;
  // Walk from the hint across the most violated face; a particle that moved a cell or two
  // is found in a few steps. A walk that hits the boundary (non-convex domain, processor
  // patch) or runs long hands over to the bin search, which is exact.
  int cell = hint;
  for (int step = 0; cell >= 0 && step < 64; ++step) {
    int face;
    if (worstFace(x, cell, face) <= tolerance_) return cell;
    cell = owner_[face] == cell ? neighbour_[face] : owner_[face];
  }
  return searchBins(x);
}

}  // namespace soilcfd
