#pragma once
// Grains outside the CFD mesh at the start: right for grains in air above the water (they
// fall into it), wrong for grains beside or below it (the mesh does not cover the DEM
// region, and they would fall dry). Above means: the ray from the grain along gravity
// enters the mesh's bounding box.
#include "soilcfd/locate.hpp"
#include "soilcfd/vec3.hpp"

namespace soilcfd {

// True if a grain at `p` falling along `gravity` reaches `box`, or if there is no gravity
// (then nothing tells where the grain will go).
bool fallsIntoBox(Vec3 p, Vec3 gravity, const Box& box);

}  // namespace soilcfd
