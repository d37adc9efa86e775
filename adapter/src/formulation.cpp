#include "soilcfd/formulation.hpp"

#include "soilcfd/errors.hpp"
#include "soilcfd/settings.hpp"

namespace soilcfd {

// The allowed values and their words are the fix keyword's (settings_fix.cpp).
Formulation parseFormulation(const std::string& name, const std::string& where) {
  if (name == "A") return Formulation::A;
  if (name == "B") return Formulation::B;
  const Setting& model = *fixCoupleSoilSettings().find("model");
  throw ConfigError(where + ": unknown value '" + name + "'; expected " + SettingTable::expected(model));
}

const char* toString(Formulation f) { return f == Formulation::A ? "A" : "B"; }

}  // namespace soilcfd
