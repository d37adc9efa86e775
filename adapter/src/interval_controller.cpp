#include "soilcfd/interval_controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "soilcfd/errors.hpp"

namespace soilcfd {

const char* toString(IntervalLimit l) {
  switch (l) {
    case IntervalLimit::MaxSteps: return "maxSteps";
    case IntervalLimit::MinSteps: return "minSteps";
    case IntervalLimit::Growth: return "growth";
    case IntervalLimit::ParticleCourant: return "particleCourant";
    case IntervalLimit::FluidCourant: return "fluidCourant";
    case IntervalLimit::ForceChange: return "forceChange";
    case IntervalLimit::PorosityChange: return "porosityChange";
    case IntervalLimit::PressureChange: return "pressureChange";
    case IntervalLimit::Event: return "event";
    case IntervalLimit::Entry: return "entry";
    case IntervalLimit::TauRatio: return "maxTauRatio";
    case IntervalLimit::Count: break;
  }
  return "?";
}

void AdaptiveSettings::validate(const std::string& where) const {
  auto bad = [&](const char* key, const std::string& allowed) {
    throw ConfigError(where + ": " + key + " must be " + allowed);
  };
  if (minSteps < 1) bad("minSteps", "an integer >= 1");
  if (maxSteps < minSteps) bad("maxSteps", "an integer >= minSteps (" + std::to_string(minSteps) + ")");
  if (!(particleCourant > 0)) bad("particleCourant", "> 0 (cells per coupling step)");
  if (!(fluidCourant > 0)) bad("fluidCourant", "> 0");
  if (!(forceChange > 0)) bad("forceChange", "> 0 (buoyant weights per coupling step)");
  if (!(porosityChange > 0 && porosityChange < 1)) bad("porosityChange", "in (0, 1)");
  if (!(pressureChange > 0)) bad("pressureChange", "> 0 (relative change per coupling step)");
  if (!(maxTauRatio > 0)) bad("maxTauRatio", "> 0");
  if (!(growth > 1)) bad("growth", "> 1");
}

IntervalChoice IntervalController::next(const CouplingRates& r, int lastSteps) const {
  const double last = lastSteps * dt_;
  IntervalChoice c{s_.maxSteps, IntervalLimit::MaxSteps};
  auto limit = [&](double seconds, IntervalLimit why) {
    if (!(seconds < c.steps * dt_)) return;  // also skips NaN and infinity
    c.steps = static_cast<int>(std::floor(seconds / dt_));
    c.limit = why;
  };
  // Changes proportional to the interval: the interval that brings each to its limit.
  auto proportional = [&](double change, double allowed, IntervalLimit why) {
    if (change > 0) limit(last * allowed / change, why);
  };
  proportional(r.particleCourant, s_.particleCourant, IntervalLimit::ParticleCourant);
  proportional(r.fluidCourant, s_.fluidCourant, IntervalLimit::FluidCourant);
  proportional(r.forceChange, s_.forceChange, IntervalLimit::ForceChange);
  proportional(r.porosityChange, s_.porosityChange, IntervalLimit::PorosityChange);
  // Accuracy, not stability: cut by at most the growth factor (header)
  const double pressure = r.pressureChange - r.pressureFloor;
  if (pressure > 0)
    limit(std::max(last * s_.pressureChange / pressure, last / s_.growth), IntervalLimit::PressureChange);
  limit(r.entryTime, IntervalLimit::Entry);
  limit(s_.maxTauRatio * r.tauEff, IntervalLimit::TauRatio);
  const int grown = static_cast<int>(std::floor(lastSteps * s_.growth));
  if (grown < c.steps) c = {grown, IntervalLimit::Growth};
  if (c.steps < s_.minSteps) c = {s_.minSteps, IntervalLimit::MinSteps};
  if (c.steps > s_.maxSteps) c = {s_.maxSteps, IntervalLimit::MaxSteps};
  return c;
}

}  // namespace soilcfd
