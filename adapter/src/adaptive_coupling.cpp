#include "soilcfd/adaptive_coupling.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "soilcfd/errors.hpp"

namespace soilcfd {
namespace {

// What the host's reductions divide by at least (OpenFOAM's VSMALL for doubles)
constexpr double kTiny = 1.0e-300;

// The entries of a .coupling text: keyword -> its words (between the keyword and ';', the
// parentheses dropped). A keyword twice, or text after the last ';', is an error.
std::map<std::string, std::vector<std::string>> readEntries(const std::string& text, const std::string& where) {
  std::string spaced;
  for (const char ch : text) {
    if (ch == ';' || ch == '(' || ch == ')') {
      spaced += ' ';
      spaced += ch;
      spaced += ' ';
    } else {
      spaced += ch;
    }
  }
  std::istringstream in(spaced);
  std::map<std::string, std::vector<std::string>> entries;
  std::string word, keyword;
  std::vector<std::string> words;
  while (in >> word) {
    if (word == "(" || word == ")") continue;
    if (word != ";") {
      if (keyword.empty()) keyword = word;
      else words.push_back(word);
      continue;
    }
    if (keyword.empty()) throw ConfigError(where + ": an entry without a keyword (a ';' alone)");
    if (!entries.emplace(keyword, words).second)
      throw ConfigError(where + ": '" + keyword + "' is given twice");
    keyword.clear();
    words.clear();
  }
  if (!keyword.empty())
    throw ConfigError(where + ": '" + keyword + "' is not ended by ';' (the file is cut short?)");
  return entries;
}

const std::vector<std::string>& entry(const std::map<std::string, std::vector<std::string>>& entries,
                                      const std::string& keyword, std::size_t count, const std::string& where) {
  const auto it = entries.find(keyword);
  if (it == entries.end()) throw ConfigError(where + ": '" + keyword + "' is missing");
  if (it->second.size() != count)
    throw ConfigError(where + ": '" + keyword + "' must have " + std::to_string(count) + " number" +
                      (count == 1 ? "" : "s") + ", it has " + std::to_string(it->second.size()));
  return it->second;
}

double number(const std::string& word, const std::string& keyword, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
    throw ConfigError(where + ": '" + keyword + "': '" + word + "' is not a finite number");
  return x;
}

}  // namespace

AdaptiveCoupling::AdaptiveCoupling(const Constants& c, int every)
    : c_(c), guards_(GuardLimits(), c.dtDem, c.implicitDrag, false, settings_.minSteps),
      nextSteps_(every), lastSteps_(every) {}

AdaptiveCoupling::AdaptiveCoupling(const Constants& c, const AdaptiveSettings& settings, std::vector<double> events)
    : c_(c), settings_(settings), controller_(new IntervalController(settings, c.dtDem)),
      events_(std::move(events)), guards_(GuardLimits(), c.dtDem, c.implicitDrag, true, settings.minSteps) {
  std::sort(events_.begin(), events_.end());
}

void AdaptiveCoupling::startFrom(double deltaT, const std::string& where) {
  if (!controller_) return;
  const double ratio = deltaT / c_.dtDem;
  const int steps = static_cast<int>(std::floor(ratio + 0.5));
  if (std::abs(ratio - steps) > 1e-6 * ratio || steps < 1)
    throw ConfigError(where + " = " + std::to_string(deltaT) + " s is not a whole number of DEM timesteps (" +
                      std::to_string(c_.dtDem) + " s)");
  nextSteps_ = lastSteps_ = steps;
}

int AdaptiveCoupling::beginSubCycle() {
  lastSteps_ = nextSteps_;
  return lastSteps_;
}

CouplingDecision AdaptiveCoupling::decide(const CouplingStep& s) {
  CouplingDecision d;
  d.adaptive = adaptive();
  CouplingRates& r = d.rates;
  r = s.rates;
  const double interval = this->interval();
  r.fluidCourant = s.maxVelocityPerSize * interval;
  r.porosityChange = s.porosityChange;
  r.porosityFlicker = s.porosityFlicker;
  r.flickerAt = s.flickerAt;
  if (s.pressureMeasured) {
    pressurePeak_ = std::max(pressurePeak_, s.maxPressure);
    const double scale = std::max(std::max(s.maxPressure, 0.1 * pressurePeak_), s.gravity * c_.cellSize);
    r.pressureChange = s.maxPressureChange / std::max(scale, kTiny);
    r.pressureFloor = pressureFloor_.update(interval, r.pressureChange);
  }
  d.warnings = guards_.check(r, lastSteps_, s.time);
  if (!controller_) {
    d.steps = nextSteps_;
    return d;
  }
  IntervalChoice c = controller_->next(r, lastSteps_);
  const double dt = c_.dtDem;
  for (const double te : events_) {
    if (std::abs(te - s.time) < 0.5 * dt) {
      c = {settings_.minSteps, IntervalLimit::Event};
      pressureFloor_.forget();
    } else if (te > s.time) {
      const int k = static_cast<int>(std::floor((te - s.time) / dt + 0.5));
      if (k < c.steps) c = {std::max(k, 1), IntervalLimit::Event};
      break;
    }
  }
  nextSteps_ = stepsToNextStop(c.steps, s);
  ++limitCount_[static_cast<int>(c.limit)];
  d.steps = nextSteps_;
  d.limit = c.limit;
  return d;
}

int AdaptiveCoupling::stepsToNextStop(int steps, const CouplingStep& s) const {
  const double dt = c_.dtDem;
  const double t = s.time;
  int n = steps;
  const long long kEnd = static_cast<long long>(std::floor((s.endTime - t) / dt + 0.5));
  if (kEnd >= 1 && kEnd < n) n = static_cast<int>(kEnd);
  if (s.writeInterval > 0) {
    const double wi = s.writeInterval;
    const double t0 = s.startTime;
    const double tWrite = t0 + (std::floor((t - t0) / wi + 1e-6) + 1) * wi;
    const long long k = static_cast<long long>(std::floor((tWrite - t) / dt + 0.5));
    if (k >= 1 && k <= n) {
      n = static_cast<int>(k);
    } else if (n < k && 3LL * n >= 2 * k) {
      // Short of the write time, but within OpenFOAM's half-step tolerance of it (header)
      n = std::max(1, static_cast<int>((2 * k - 1) / 3));
    }
  }
  return n;
}

std::string AdaptiveCoupling::stateText() const {
  std::ostringstream os;
  os.precision(17);
  const std::array<double, 3> floor = pressureFloor_.state();
  os << "pressurePeak " << pressurePeak_ << ";\n"
     << "pressureFloor (" << floor[0] << ' ' << floor[1] << ' ' << floor[2] << ");\n"
     << "nextSteps " << nextSteps_ << ";\n";
  return os.str();
}

void AdaptiveCoupling::restore(const std::string& text, const std::string& where) {
  const auto entries = readEntries(text, where);
  for (const auto& e : entries)
    if (e.first != "pressurePeak" && e.first != "pressureFloor" && e.first != "nextSteps")
      throw ConfigError(where + ": unknown keyword '" + e.first +
                        "' (allowed: pressurePeak, pressureFloor, nextSteps)");
  const double peak = number(entry(entries, "pressurePeak", 1, where)[0], "pressurePeak", where);
  const std::vector<std::string>& f = entry(entries, "pressureFloor", 3, where);
  const std::array<double, 3> floor{number(f[0], "pressureFloor", where), number(f[1], "pressureFloor", where),
                                    number(f[2], "pressureFloor", where)};
  const std::string& n = entry(entries, "nextSteps", 1, where)[0];
  char* end = nullptr;
  errno = 0;
  const long steps = std::strtol(n.c_str(), &end, 10);
  if (end == n.c_str() || *end != '\0' || errno == ERANGE || steps < 1 || steps > 2147483647L)
    throw ConfigError(where + ": 'nextSteps': '" + n + "' is not an integer >= 1");
  pressurePeak_ = peak;
  pressureFloor_.restore(floor);
  if (controller_) nextSteps_ = lastSteps_ = static_cast<int>(steps);
}

}  // namespace soilcfd
