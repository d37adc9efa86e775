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

  double beta(const DragInput& in) const override { return betaOf(in, shared(in)); }
  double slope(const DragInput& in) const override { return slopeOf(shared(in)); }
  double betaAndSlope(const DragInput& in, double* slope) const override {
    const Shared p = shared(in);
    *slope = slopeOf(p);
    return betaOf(in, p);
  }

  // The slope is T + D: T = a sqrt(u) / s, Dallavalle's, grows with the slip, as sqrt(u)
  // at most; D = ln(n) dip h(g) / ln 10 with h(g) = g exp(-g^2/2), Di Felice's exponent's,
  // has |h| <= exp(-1/2) and |dh/dg| <= 1, so it moves by at most |ln n| dip / ln 10 per
  // decade of Re. Over the window T stays between its two ends and D within that of its
  // value here; |ln n| <= (1 - n) / sqrt(n) and ln(f) <= (f - 1) / sqrt(f) (f >= 1) keep the
  // bound free of logarithms and exponentials: three square roots instead of a second
  // evaluation.
  double slopeBound(const DragInput& in, double slopeHere, double upTo) const override {
    if (!(in.slip > 0.0) || !(upTo >= in.slip)) return DragLaw::slopeBound(in, slopeHere, upTo);
    const double f = upTo / in.slip;
    const double root = c_.cdA * std::sqrt(in.slip);
    const double stokes = c_.cdB * std::sqrt(in.mu / (in.porosity * in.rhoFluid * in.diameter));
    const double dallavalle = root / (root + stokes);
    const double rootThere = root * std::sqrt(f);
    const double dallavalleThere = rootThere / (rootThere + stokes);
    const double perDecade = (1.0 - in.porosity) / std::sqrt(in.porosity) * c_.chiDip / std::log(10.0);
    const double cap = perDecade * std::exp(-0.5);
    const double moved = perDecade * (f - 1.0) / (std::sqrt(f) * std::log(10.0));
    const double diFelice = slopeHere - dallavalle;
    const double low = dallavalle + std::fmax(diFelice - moved, -cap);
    const double high = dallavalleThere + std::fmin(diFelice + moved, cap);
    const double bound = std::fmax(std::fabs(low), std::fabs(high));
    // Where the bound is loose (the Stokes regime, where D and its change are in fact
    // negligible), it would narrow the window and cost more evaluations than it saves: the
    // slope at the far end is evaluated instead.
    if (bound > 1.25 * std::fabs(slopeHere)) return DragLaw::slopeBound(in, slopeHere, upTo);
    return bound;
  }

  // What beta and its slope share: the square roots, the logarithms of Re and of n and the
  // exponential of chi, so that the fix, which needs both, pays two logs and two exps (n's
  // power as exp((1 - chi) ln n), which costs half of pow; log10 as log, a third cheaper).
  struct Shared {
    double root, s;       // a sqrt|u_r| and a sqrt|u_r| + b sqrt(mu/(n rho d))
    double logN;          // ln n
    bool flowing;         // Re_p > 0
    double g, gauss;      // c - log10 Re_p and exp(-g^2/2)
  };

  Shared shared(const DragInput& in) const {
    const double Re = particleReynolds(in);
    Shared p{};
    p.root = c_.cdA * std::sqrt(in.slip);
    p.s = p.root + c_.cdB * std::sqrt(in.mu / (in.porosity * in.rhoFluid * in.diameter));
    p.logN = std::log(in.porosity);
    p.flowing = Re > 0.0;
    if (p.flowing) {
      p.g = c_.dipLog10Re - std::log(Re) * kInvLn10;
      p.gauss = std::exp(-0.5 * p.g * p.g);
    }
    return p;
  }

  // C_d |u_r| rewritten as s^2 = (a sqrt|u_r| + b sqrt(mu/(n rho d)))^2 so that it stays
  // finite (Stokes-like) as the slip goes to zero instead of dividing 0 by 0.
  double betaOf(const DragInput& in, const Shared& p) const {
    const double chi = p.flowing ? c_.chiLow - c_.chiDip * p.gauss : c_.chiLow;
    return 0.125 * kPi * in.rhoFluid * in.diameter * in.diameter * p.s * p.s * std::exp((1.0 - chi) * p.logN);
  }

  // d ln beta / d ln u = 2 d ln s / d ln u - ln(n) d chi / d ln Re, with
  // d ln s / d ln u = (a/2) sqrt(u) / s and d chi / d log10 Re = -dip g exp(-g^2/2).
  double slopeOf(const Shared& p) const {
    if (!p.flowing) return 0.0;
    const double dChiDlog10Re = -c_.chiDip * p.g * p.gauss;
    return p.root / p.s - p.logN * dChiDlog10Re * kInvLn10;
  }

  static constexpr double kInvLn10 = 0.43429448190325182765;  // 1 / ln 10
  DiFeliceCoefficients c_;
};

const Registrar<DragLaw, DiFelice> registerDiFelice(
    "difelice", "Di Felice 1994 with Dallavalle C_d, seed eqs. 3-5");

}  // namespace
}  // namespace soilcfd
