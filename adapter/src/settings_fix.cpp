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
          integerSetting("every", "100", 1, 1000000, "",
                         "DEM steps per CFD step; the only place this is set: controlDict `deltaT` must equal "
                         "`every` × `timestep`"),
          choiceSetting("model", "B",
                        {{"A", "fluid -n grad p, particle drag n^(2-chi) and -V grad p"},
                         {"B", "fluid -grad p, particle drag n^(1-chi) and Archimedes buoyancy"}},
                        "formulation: which pressure force the fluid and the particles carry (README, How it works)"),
          choiceSetting("drag", "difelice", ChoiceList(dragLaws),
                        "drag law (registry: a new law is one file in `adapter/src/`)"),
          switchSetting("buoyancy", "yes",
                        "Archimedes force −ρ_f V g (and −V∇p′ in model A); needs a `fix gravity`, whose vector it "
                        "uses"),
          switchSetting("implicit", "yes",
                        "drag in velocity Verlet's half-kick taken backward-Euler with the grain's other forces "
                        "balanced as at a steady state: F = (1 − θ) β (u* − v) + θ F_last, θ = k/(1 + k), "
                        "k = βΔt·Gain/2m. A grain whose velocity does not change (resting on contacts, frozen, at "
                        "its terminal velocity) receives exactly the closure's β (u* − v) for any Δt/τ_eff; it "
                        "never overshoots the fluid velocity, and with stiff contacts it stays bounded where "
                        "scaling β alone by 1/(1 + k) diverges (`adapter/include/soilcfd/grain_drag.hpp`). Same "
                        "as explicit when βΔt/m ≪ 1"),
          switchSetting("continuity", "yes",
                        "over the sub-cycle the fluid velocity a particle sees answers its own change of velocity "
                        "as the mixture's continuity requires: U* = U_n − (1 − n)/n (v − v_n), v_n its velocity "
                        "at the sub-cycle's start. No effect at a steady state or in dilute flow; it keeps a "
                        "packing of n < 0.5 stable with intervals of many τ_eff (README, Numerical stability)"),
          realSetting("slip_tol", "1e-3", 0.0, 0.1, false, true, "",
                      "the drag law is evaluated again only when the particle's slip leaves a window around the "
                      "slip of its last evaluation in the sub-cycle, sized from the law's sensitivity "
                      "dlnβ/dln(slip) so that the drag force errs by about `slip_tol` of the larger of the drag "
                      "and the grain's buoyant weight. 0 evaluates it every DEM step. soilFoam's end-of-run "
                      "report gives the share of grain-steps that evaluated it"),
      });
  return table;
}

namespace {
const SettingTableRegistrar registerFix(fixCoupleSoilSettings());
}

}  // namespace soilcfd
