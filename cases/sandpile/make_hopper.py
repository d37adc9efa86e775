#!/usr/bin/python3
"""Writes the hopper of the sandpile case as an ASCII STL.

Slot (quasi-2D): two plane walls inclined at `angle` from the horizontal form a wedge
hopper spanning the slot thickness t (y from 0 to t), with an orifice of width `orifice`
centred at x = 0 at height `z_outlet`, and walls rising to `z_top`. The slot's front and
back walls are plain LIGGGHTS planes, the base a layer of glued grains (see in.sandpile).

Cone (3D, `--cone`, no t): a conical hopper on the z axis, its wall at `angle` from the
horizontal, the orifice a circle of diameter `orifice` at `z_outlet`; 96 facets around
(the polygon's flats sit 0.05 % inside the circle). See in.sandpile (cone 1).

usage: make_hopper.py OUT.stl angle_deg orifice z_outlet z_top t
       make_hopper.py --cone OUT.stl angle_deg orifice z_outlet z_top
"""
import math
import sys


def quad(f, a, b, c, d):
    """Two triangles a-b-c, a-c-d."""
    for tri in ((a, b, c), (a, c, d)):
        f.write("  facet normal 0 0 0\n    outer loop\n")
        for v in tri:
            f.write(f"      vertex {v[0]:.9g} {v[1]:.9g} {v[2]:.9g}\n")
        f.write("    endloop\n  endfacet\n")


def cone(out, angle, orifice, z0, z1, segments=96):
    r0 = orifice / 2
    r1 = r0 + (z1 - z0) / math.tan(math.radians(angle))
    with open(out, "w") as f:
        f.write("solid hopper\n")
        for k in range(segments):
            a, b = 2 * math.pi * k / segments, 2 * math.pi * ((k + 1) % segments) / segments   # the seam closes exactly
            ring = lambda r, z, t: (r * math.cos(t), r * math.sin(t), z)
            quad(f, ring(r0, z0, a), ring(r0, z0, b), ring(r1, z1, b), ring(r1, z1, a))
        f.write("endsolid hopper\n")


def main():
    if sys.argv[1] == "--cone":
        cone(sys.argv[2], *map(float, sys.argv[3:7]))
        return
    out, angle, orifice, z0, z1, t = sys.argv[1], *map(float, sys.argv[2:7])
    run = (z1 - z0) / math.tan(math.radians(angle))
    h = orifice / 2
    with open(out, "w") as f:
        f.write("solid hopper\n")
        quad(f, (h, 0, z0), (h + run, 0, z1), (h + run, t, z1), (h, t, z0))          # right wall
        quad(f, (-h, 0, z0), (-h, t, z0), (-h - run, t, z1), (-h - run, 0, z1))      # left wall
        f.write("endsolid hopper\n")


if __name__ == "__main__":
    main()
