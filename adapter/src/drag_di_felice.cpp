// Di Felice drag, seed eqs. (3)-(5):
//   F_d = (pi/8) C_d rho_f d^2 |u_f - v_p| (u_f - v_p) n^(1-chi)
//   C_d = (a + b / sqrt(Re_p))^2                  (Dallavalle: a = 0.63, b = 4.8)
//   chi = chi0 - dip exp(-(c - log10 Re_p)^2 / 2) (chi0 = 3.7, dip = 0.65, c = 1.5)
//   Re_p = n rho_f d |u_f - v_p| / mu
// R. Di Felice, Int. J. Multiphase Flow 20(1):153-159, 1994. The constants are the fix's
// keywords difelice_cd_a, difelice_cd_b, difelice_chi, difelice_chi_dip, difelice_dip_re
// (settings_fix.cpp), the published values by default.
#include <cmath>

#include "soilcfd/buoyancy.hpp"
#include "soilcfd/drag.hpp"
#include "soilcfd/settings.hpp"

namespace soilcfd {

DiFeliceCoefficients diFeliceCoefficients(const Settings& s) {
  return {s.real("difelice_cd_a"), s.real("difelice_cd_b"), s.real("difelice_chi"), s.real("difelice_chi_dip"),
          s.real("difelice_dip_re")};
}

double diFeliceChi(double Re, const DiFeliceCoefficients& c) {
  if (!(Re > 0.0)) return c.chiLow;
  const double g = c.dipLog10Re - std::log10(Re);
  return c.chiLow - c.chiDip * std::exp(-0.5 * g * g);
}

double dallavalleCd(double Re, const DiFeliceCoefficients& c) {
  const double s = c.cdA + c.cdB / std::sqrt(Re);
  return s * s;
}

namespace {

class DiFelice final : public DragLaw {
 public:
  explicit DiFelice(const Settings& s) : c_(diFeliceCoefficients(s)) {}

  double beta(const DragInput& in) const override {
    double unused;
    return betaAndSlope(in, &unused);
  }

  double slope(const DragInput& in) const override {
    double s;
    betaAndSlope(in, &s);
    return s;
  }

  // beta: C_d |u_r| rewritten as (a sqrt|u_r| + b sqrt(mu/(n rho d)))^2 so that it stays
  // finite (Stokes-like) as the slip goes to zero instead of dividing 0 by 0.
  // slope: d ln beta / d ln u = 2 d ln s / d ln u - ln(n) d chi / d ln Re, with
  // d ln s / d ln u = (a/2) sqrt(u) / s and d chi / d log10 Re = -dip g exp(-g^2/2),
  // g = c - log10 Re. The two share the square roots, the logarithm of Re and the
  // exponential of chi: beta and its slope together cost one logarithm more than beta.
  double betaAndSlope(const DragInput& in, double* slope) const override {
    const double Re = particleReynolds(in);
    const double root = c_.cdA * std::sqrt(in.slip);
    const double s = root + c_.cdB * std::sqrt(in.mu / (in.porosity * in.rhoFluid * in.diameter));
    double chi = c_.chiLow;
    *slope = 0.0;
    if (Re > 0.0) {
      const double g = c_.dipLog10Re - std::log10(Re);
      const double gauss = std::exp(-0.5 * g * g);
      chi = c_.chiLow - c_.chiDip * gauss;
      const double dChiDlog10Re = -c_.chiDip * g * gauss;
      *slope = root / s - std::log(in.porosity) * dChiDlog10Re / std::log(10.0);
    }
    return 0.125 * kPi * in.rhoFluid * in.diameter * in.diameter * s * s * std::pow(in.porosity, 1.0 - chi);
  }

 private:
  DiFeliceCoefficients c_;
};

const Registrar<DragLaw, DiFelice> registerDiFelice(
    "difelice", "Di Felice 1994 with Dallavalle C_d, seed eqs. 3-5");

}  // namespace
}  // namespace soilcfd
