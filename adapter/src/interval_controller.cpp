#include "soilcfd/interval_controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "soilcfd/checks.hpp"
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

AdaptiveSettings::AdaptiveSettings()
    : AdaptiveSettings(adaptiveCouplingSettings().parse({}, adaptiveCouplingSettings().name())) {}

AdaptiveSettings::AdaptiveSettings(const Settings& v)
    : minSteps(static_cast<int>(v.integer("minSteps"))),
      maxSteps(static_cast<int>(v.integer("maxSteps"))),
      particleCourant(v.real("particleCourant")),
      fluidCourant(v.real("fluidCourant")),
      forceChange(v.real("forceChange")),
      porosityChange(v.real("porosityChange")),
      pressureChange(v.real("pressureChange")),
      maxTauRatio(v.real("maxTauRatio")),
      growth(v.real("growth")) {}

// Each value against its declared range (values set in code skip the parser), then what
// depends on two of them.
void AdaptiveSettings::validate(const std::string& where) const {
  const SettingTable& t = adaptiveCouplingSettings();
  auto check = [&](const char* key, double x) {
    const Setting& s = *t.find(key);
    if (s.kind == SettingKind::Integer)
      requireInteger(where, key, x, s.range, s.doc);
    else
      requireNumber(where, key, x, s.range, s.doc);
  };
  check("minSteps", minSteps);
  check("maxSteps", maxSteps);
  check("particleCourant", particleCourant);
  check("fluidCourant", fluidCourant);
  check("forceChange", forceChange);
  check("porosityChange", porosityChange);
  check("pressureChange", pressureChange);
  check("maxTauRatio", maxTauRatio);
  check("growth", growth);
  if (maxSteps < minSteps)
    throw ConfigError(where + ": maxSteps must be an integer >= minSteps (" + std::to_string(minSteps) + ")");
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
