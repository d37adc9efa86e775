#include "soilcfd/mesh_cover.hpp"

#include <algorithm>
#include <limits>

namespace soilcfd {

bool fallsIntoBox(Vec3 p, Vec3 gravity, const Box& box) {
  if (norm(gravity) == 0.0) return true;
  const double pos[3] = {p.x, p.y, p.z}, dir[3] = {gravity.x, gravity.y, gravity.z};
  const double lo[3] = {box.min.x, box.min.y, box.min.z}, hi[3] = {box.max.x, box.max.y, box.max.z};
  // Slabs: the part of the ray p + s g, s >= 0, inside each pair of faces
  double enter = 0.0, leave = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; k++) {
    if (dir[k] == 0.0) {
      if (pos[k] < lo[k] || pos[k] > hi[k]) return false;
      continue;
    }
    const double a = (lo[k] - pos[k]) / dir[k], b = (hi[k] - pos[k]) / dir[k];
    enter = std::max(enter, std::min(a, b));
    leave = std::min(leave, std::max(a, b));
  }
  return enter <= leave;
}

}  // namespace soilcfd
