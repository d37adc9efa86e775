#include "soilcfd/checks.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "soilcfd/errors.hpp"

namespace soilcfd {

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (loEnd == End::Open && !(x > lo)) return false;
  if (loEnd == End::Closed && !(x >= lo)) return false;
  if (hiEnd == End::Open && !(x < hi)) return false;
  if (hiEnd == End::Closed && !(x <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  if (loEnd != End::None && hiEnd != End::None)
    return "in " + std::string(loEnd == End::Open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hiEnd == End::Open ? ")" : "]");
  if (loEnd != End::None) return (loEnd == End::Open ? "> " : ">= ") + formatNumber(lo);
  if (hiEnd != End::None) return (hiEnd == End::Open ? "< " : "<= ") + formatNumber(hi);
  return "";
}

std::string formatNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  if (x == std::floor(x) && std::fabs(x) < 1e15) {  // whole numbers as such: 1000000, not 1e+06
    std::snprintf(buf, sizeof buf, "%.0f", x);
    return buf;
  }
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

namespace {

[[noreturn]] void refuse(const std::string& where, const std::string& key, double value,
                         const std::string& allowed, const std::string& meaning) {
  std::string msg = where + ": " + key + " = " + formatNumber(value) + " is not allowed: it must be " + allowed;
  if (!meaning.empty()) msg += " (" + meaning + ")";
  throw ConfigError(msg);
}

}  // namespace

void requireNumber(const std::string& where, const std::string& key, double value, const Range& range,
                   const std::string& meaning) {
  if (range.contains(value)) return;
  const std::string r = range.describe();
  refuse(where, key, value, "a finite number" + (r.empty() ? "" : " " + r), meaning);
}

void requireInteger(const std::string& where, const std::string& key, double value, const Range& range,
                    const std::string& meaning) {
  if (range.contains(value) && value == std::floor(value)) return;
  const std::string r = range.describe();
  refuse(where, key, value, "a whole number" + (r.empty() ? "" : " " + r), meaning);
}

bool parseNonFiniteWord(const std::string& word, double& x) {
  std::string w = word;
  std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
  bool negative = false;
  if (!w.empty() && (w[0] == '-' || w[0] == '+')) {
    negative = w[0] == '-';
    w.erase(0, 1);
  }
  if (w == "nan" || w == "-nan") {
    x = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (w == "inf" || w == "infinity") {
    x = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return true;
  }
  return false;
}

}  // namespace soilcfd
