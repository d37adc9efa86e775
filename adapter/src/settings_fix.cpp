// The keywords of the LIGGGHTS fix couple/soil (fix ID all couple/soil keyword value ...).
#include "soilcfd/drag.hpp"
#include "soilcfd/settings.hpp"

namespace soilcfd {

namespace {

std::vector<std::pair<std::string, std::string>> dragLaws() {
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto& [name, entry] : DragRegistry::instance().entries()) names.push_back({name, entry.description});
  return names;
}

}  // namespace

const SettingTable& fixCoupleSoilSettings() {
  static const SettingTable table(
      "fix couple/soil",
      {
          integerSetting("every", "100", Range::closed(1, 1000000), "",
                         "DEM steps per CFD step; controlDict `deltaT` must equal `every` x `timestep`"),
          choiceSetting("model", "B",
                        {{"A", "fluid -n grad p, particle drag n^(2-chi) and -V grad p"},
                         {"B", "fluid -grad p, particle drag n^(1-chi) and Archimedes buoyancy"}},
                        "formulation: the pressure force the fluid and the particles carry"),
          choiceSetting("drag", "difelice", ChoiceList(dragLaws), "drag law"),
          switchSetting("buoyancy", "yes",
                        "Archimedes force -rho_f V g (and -V grad p' in model A); needs a `fix gravity`"),
          switchSetting("implicit", "yes",
                        "drag integrated implicitly in velocity Verlet's half-kick, exact at a steady state"),
          switchSetting("continuity", "yes",
                        "the fluid velocity a particle sees answers its own change of velocity over the "
                        "sub-cycle, as the mixture's continuity requires"),
          realSetting("slip_tol", "1e-3", Range::closedOpen(0.0, 0.1), "",
                      "drag law evaluated again once the force would change by this fraction; 0: every step"),
      });
  return table;
}

namespace {
const SettingTableRegistrar registerFix(fixCoupleSoilSettings());
}

}  // namespace soilcfd
