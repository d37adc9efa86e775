#pragma once
// Drag closures: F_d = beta * (u_f - v_p), with beta >= 0 in kg/s.
//
// Every law returns beta in the seed paper's form (CFDEM's "model B"): the drag that the
// particle feels when the fluid equation carries -grad p. Formulation A multiplies it by n
// (see formulation.hpp). Laws are small pure objects registered by name, so a new law is
// one .cpp file with one Registrar line; a law with coefficients reads them from the fix's
// settings (its constructor), where they are declared with their defaults (settings_fix.cpp).
#include <cmath>
#include <string>

#include "soilcfd/buoyancy.hpp"
#include "soilcfd/registry.hpp"

namespace soilcfd {

struct DragInput {
  double diameter;   // d_p [m]
  double rhoFluid;   // rho_f [kg/m^3]
  double mu;         // dynamic viscosity [Pa s]
  double porosity;   // n, void fraction of the cell holding the particle, in (0, 1]
  double slip;       // |u_f - v_p| [m/s]
};

// Particle Reynolds number as the seed paper defines it: Re_p = n rho_f d |u_f - v_p| / mu.
inline double particleReynolds(const DragInput& in) {
  return in.porosity * in.rhoFluid * in.diameter * in.slip / in.mu;
}

// Stokes' drag coefficient of an isolated sphere, 3 pi mu d [kg/s]: the scale the laws that
// publish a normalised drag (F = F_d / (3 pi mu d |u|)) multiply.
inline double stokesBeta(const DragInput& in) { return 3.0 * kPi * in.mu * in.diameter; }

// Schiller-Naumann's correction of the isolated sphere's Stokes drag, Re_p < 1000:
// F = 3 pi mu d |u_f - v_p| (1 + 0.15 Re_p^0.687).
inline double schillerNaumann(double Re) { return 1.0 + 0.15 * std::pow(Re, 0.687); }

class DragLaw {
 public:
  virtual ~DragLaw() = default;
  // beta [kg/s] for the formulation-B drag, finite as slip -> 0.
  virtual double beta(const DragInput& in) const = 0;
  // d ln(beta) / d ln(slip) here: how strongly beta follows the slip (the fix's slip_tol
  // window). Measured with one more evaluation unless the law knows it exactly.
  virtual double slope(const DragInput& in) const;
  // beta and, in *slope, the slope at the same point: the fix needs both whenever it
  // evaluates the law. A law whose two share their costly parts (logarithms,
  // exponentials) says so here; by default the two calls.
  virtual double betaAndSlope(const DragInput& in, double* slope) const;
  // An upper bound of |slope| over the slips from in.slip up to `upTo`, given the slope at
  // in.slip: what the fix's slip window is sized with (grain_drag.cpp). By default the larger
  // of the two ends' (one more evaluation); a law that bounds it in closed form, cheaper,
  // says so.
  virtual double slopeBound(const DragInput& in, double slopeHere, double upTo) const;
  // The particle Reynolds number up to which the law holds (the fix warns beyond it).
  virtual double maxReynolds() const;
};

using DragRegistry = ModelRegistry<DragLaw>;
extern template class Registry<std::unique_ptr<DragLaw>, const Settings&>;  // registries.cpp

// The constants of seed eq. (5), as the fix's keywords give them (difelice_*; the published
// values are their defaults):
//   C_d(Re_p) = (cdA + cdB / sqrt(Re_p))^2                              Dallavalle
//   chi(Re_p) = chiLow - chiDip exp(-(dipLog10Re - log10 Re_p)^2 / 2)  Di Felice (1994)
struct DiFeliceCoefficients {
  double cdA, cdB, chiLow, chiDip, dipLog10Re;
};
DiFeliceCoefficients diFeliceCoefficients(const Settings& fixSettings);

// Di Felice voidage exponent chi(Re_p); chi -> chiLow (3.7) as Re_p -> 0.
double diFeliceChi(double Re, const DiFeliceCoefficients& c);

// Dallavalle drag coefficient C_d(Re_p).
double dallavalleCd(double Re, const DiFeliceCoefficients& c);

}  // namespace soilcfd
