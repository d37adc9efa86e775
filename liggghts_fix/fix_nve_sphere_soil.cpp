/* ----------------------------------------------------------------------
   soilcfd - LIGGGHTS/OpenFOAM coupling for soils: fix nve/sphere/soil
------------------------------------------------------------------------- */

#include "fix_nve_sphere_soil.h"

#include <cstring>
#include <string>

#include "domain.h"
#include "fix_couple_soil.h"
#include "modify.h"

using namespace LAMMPS_NS;

#define HERE "fix_nve_sphere_soil.cpp", __LINE__

FixNVESphereSoil::FixNVESphereSoil(LAMMPS *lmp, int narg, char **arg) :
  FixNVESphere(lmp, narg, arg), couple(NULL)
{
}

void FixNVESphereSoil::init()
{
  FixNVESphere::init();
  couple = NULL;
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, "couple/soil") == 0)
      couple = static_cast<FixCoupleSoil *>(modify->fix[i]);
  if (!couple)
    error_all_shown(lmp, HERE, std::string("fix ") + id + " nve/sphere/soil: folds the drag of a couple/soil fix "
                    "into the integration, and none is defined before this run; define 'fix ID all couple/soil "
                    "...' first, or integrate with nve/sphere");
}

// nve/sphere's second half-kick, the grains' drag and buoyancy added to their force first
void FixNVESphereSoil::final_integrate()
{
  FixCoupleSoil::Kick kick;
  kick.dtf = dtf;
  kick.massFactor = onePlusCAddRhoFluid_;  // nve/sphere's added mass (update CAddRhoFluid)
  // nve/sphere's moments of inertia: discs in 2D, spheres in 3D
  kick.dtfRotate = domain->dimension == 2 ? dtf / 0.5 : dtf / 0.4;
  couple->drag_and_kick(groupbit, kick);
}
