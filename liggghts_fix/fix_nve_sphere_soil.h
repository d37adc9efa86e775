/* ----------------------------------------------------------------------
   soilcfd - LIGGGHTS/OpenFOAM coupling for soils

   fix ID group nve/sphere/soil [the keywords of nve/sphere]

   nve/sphere with couple/soil's drag folded into its second half-kick. With
   nve/sphere, each DEM step walks the grains twice after the forces: once in
   couple/soil's post_force (drag and buoyancy from the velocity, added to the
   force) and once in nve/sphere's final_integrate (the velocity from the force).
   This fix does both in one pass, reading each grain's velocity and force once:
   in a contact-free suspension, where those passes are most of a DEM step, that
   is what the coupling costs. Same positions and velocities as nve/sphere with
   couple/soil, to rounding (the drag is added after every post-force fix, not
   in couple/soil's place among them). A grain whose force a fix sets (freeze,
   setforce, aveforce, ...) cannot be integrated so, nor a grain that two of
   these fixes integrate: couple/soil says so.
   docs/user/fix_couple_soil.md.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(nve/sphere/soil,FixNVESphereSoil)

#else

#ifndef LMP_FIX_NVE_SPHERE_SOIL_H
#define LMP_FIX_NVE_SPHERE_SOIL_H

#include "fix_nve_sphere.h"

namespace LAMMPS_NS {

class FixNVESphereSoil : public FixNVESphere {
 public:
  FixNVESphereSoil(class LAMMPS *, int, char **);
  void init();
  void final_integrate();

 private:
  class FixCoupleSoil *couple;  // the script's couple/soil fix (init)
};

}  // namespace LAMMPS_NS

#endif
#endif
