#include "soilcfd/formulation.hpp"

#include "soilcfd/errors.hpp"

namespace soilcfd {

Formulation parseFormulation(const std::string& name, const std::string& where) {
  if (name == "A") return Formulation::A;
  if (name == "B") return Formulation::B;
  throw ConfigError(where + ": unknown value '" + name +
                    "'; allowed: A (fluid -n grad p, particle drag n^(2-chi) and -V grad p), "
                    "B (fluid -grad p, particle drag n^(1-chi) and Archimedes buoyancy)");
}

const char* toString(Formulation f) { return f == Formulation::A ? "A" : "B"; }

}  // namespace soilcfd
