// Stokes drag with the Di Felice voidage factor at its low-Re limit:
//   F_d = 3 pi mu d (u_f - v_p) n^(1-3.7)
// Useful as a reference law in tests and for creeping flow (Re_p << 1).
#include <cmath>

#include "soilcfd/buoyancy.hpp"
#include "soilcfd/drag.hpp"

namespace soilcfd {
namespace {

class Stokes final : public DragLaw {
 public:
  double beta(const DragInput& in) const override {
    return 3.0 * kPi * in.mu * in.diameter * std::pow(in.porosity, 1.0 - 3.7);
  }
  double slope(const DragInput&) const override { return 0.0; }  // beta does not depend on the slip
  // Stokes' drag is about 15 % below the measured one at Re_p = 1 and falls further behind
  double maxReynolds() const override { return 1.0; }
};

const Registrar<DragLaw, Stokes> registerStokes(
    "stokes", "3 pi mu d with voidage n^(-2.7), for Re_p << 1");

}  // namespace
}  // namespace soilcfd
