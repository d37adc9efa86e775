#pragma once
// A three-component vector for the adapter. Plain aggregate, no host types.
#include <cmath>

namespace soilcfd {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
inline Vec3 load3(const double* p) { return {p[0], p[1], p[2]}; }
inline void store3(Vec3 a, double* p) { p[0] = a.x; p[1] = a.y; p[2] = a.z; }

}  // namespace soilcfd
