// Di Felice drag, seed eqs. (3)-(5):
//   F_d = (pi/8) C_d rho_f d^2 |u_f - v_p| (u_f - v_p) n^(1-chi)
//   C_d = (0.63 + 4.8 / sqrt(Re_p))^2            (Dallavalle)
//   chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2 / 2)
//   Re_p = n rho_f d |u_f - v_p| / mu
// R. Di Felice, Int. J. Multiphase Flow 20(1):153-159, 1994.
#include <cmath>

#include "soilcfd/buoyancy.hpp"
#include "soilcfd/drag.hpp"

namespace soilcfd {

double diFeliceChi(double Re) {
  if (!(Re > 0.0)) return 3.7;
  const double a = 1.5 - std::log10(Re);
  return 3.7 - 0.65 * std::exp(-0.5 * a * a);
}

double dallavalleCd(double Re) {
  const double s = 0.63 + 4.8 / std::sqrt(Re);
  return s * s;
}

namespace {

class DiFelice final : public DragLaw {
 public:
  double beta(const DragInput& in) const override {
    const double Re = particleReynolds(in);
    // C_d |u_r| rewritten as (0.63 sqrt|u_r| + 4.8 sqrt(mu/(n rho d)))^2 so that it stays
    // finite (Stokes-like) as the slip goes to zero instead of dividing 0 by 0.
    const double s = 0.63 * std::sqrt(in.slip) +
                     4.8 * std::sqrt(in.mu / (in.porosity * in.rhoFluid * in.diameter));
    const double cdTimesSlip = s * s;
    return 0.125 * kPi * in.rhoFluid * in.diameter * in.diameter *
           cdTimesSlip * std::pow(in.porosity, 1.0 - diFeliceChi(Re));
  }

  // d ln beta / d ln u = 2 d ln s / d ln u - ln(n) d chi / d ln Re, with
  // d ln s / d ln u = 0.315 sqrt(u) / s and d chi / d log10 Re = -0.65 a exp(-a^2/2),
  // a = 1.5 - log10 Re: as cheap as the parts of beta it shares.
  double slope(const DragInput& in) const override {
    const double Re = particleReynolds(in);
    if (!(Re > 0.0)) return 0.0;
    const double root = 0.63 * std::sqrt(in.slip);
    const double s = root + 4.8 * std::sqrt(in.mu / (in.porosity * in.rhoFluid * in.diameter));
    const double a = 1.5 - std::log10(Re);
    const double dChiDlog10Re = -0.65 * a * std::exp(-0.5 * a * a);
    return root / s - std::log(in.porosity) * dChiDlog10Re / std::log(10.0);
  }
};

const Registrar<DragLaw, DiFelice> registerDiFelice(
    "difelice", "Di Felice 1994 with Dallavalle C_d, seed eqs. 3-5");

}  // namespace
}  // namespace soilcfd
