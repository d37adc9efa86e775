#pragma once
// Numbers read from the user's files are checked here before any code uses them: NaN and
// infinity are never allowed, and each setting has a range. The message is complete on its
// own (ConfigError): "<where>: <key> = <value> is not allowed: it must be <range> (<meaning>)",
// e.g. "constant/transportProperties: nu = 0 is not allowed: it must be a finite number > 0
// (kinematic viscosity of the pore fluid, m^2/s)".
#include <string>

namespace soilcfd {

// An interval of the real line; either end may be open, closed or absent.
struct Range {
  enum class End { None, Open, Closed };
  double lo = 0.0, hi = 0.0;
  End loEnd = End::None, hiEnd = End::None;

  static Range any() { return {}; }
  static Range above(double lo) { return {lo, 0.0, End::Open, End::None}; }      // > lo
  static Range atLeast(double lo) { return {lo, 0.0, End::Closed, End::None}; }  // >= lo
  static Range open(double lo, double hi) { return {lo, hi, End::Open, End::Open}; }
  static Range closedOpen(double lo, double hi) { return {lo, hi, End::Closed, End::Open}; }
  static Range closed(double lo, double hi) { return {lo, hi, End::Closed, End::Closed}; }

  bool contains(double x) const;
  // "> 0", ">= 1", "in (0, 1)", "in [0, 0.1)", or "" for any()
  std::string describe() const;
};

// How a value is shown in a message: "nan", "inf", "-inf", or the shortest form that reads
// back as the same double (so 0.49999961 is not shown as 0.5).
std::string formatNumber(double x);

// Throws ConfigError unless `value` is finite and within `range`. `meaning` (may be empty)
// says what the setting is and its unit.
void requireNumber(const std::string& where, const std::string& key, double value,
                   const Range& range, const std::string& meaning = "");

// As requireNumber, and the value must be a whole number.
void requireInteger(const std::string& where, const std::string& key, double value,
                    const Range& range, const std::string& meaning = "");

// A word a user may write for a number that is not finite ("nan", "inf", "-Infinity", ...):
// true and its value in `x`; false for any other word.
bool parseNonFiniteWord(const std::string& word, double& x);

}  // namespace soilcfd
