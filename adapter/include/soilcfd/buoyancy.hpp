#pragma once
// Archimedes buoyancy, seed eq. (6): F_b = -rho_f V_p g, with V_p = pi d^3 / 6.
// (The seed writes (1/6) pi rho d^3 g for its magnitude; the force points against g.)
#include "soilcfd/vec3.hpp"

namespace soilcfd {

constexpr double kPi = 3.14159265358979323846;

inline double sphereVolume(double diameter) { return kPi * diameter * diameter * diameter / 6.0; }

inline Vec3 buoyancy(double diameter, double rhoFluid, Vec3 gravity) {
  return (-rhoFluid * sphereVolume(diameter)) * gravity;
}

}  // namespace soilcfd
