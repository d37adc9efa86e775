#!/usr/bin/env python3
"""The dense scene's beads, for both codes: OpenFOAM's Goldschmidt tutorial lattice.

5 x 50 x 99 beads (d = 2.5 mm) 3 mm apart, at rest, the lowest layer 1.5 mm above the
bottom: x in -6..6 mm, y in -73.5..73.5 mm, z in 1.5..295.5 mm (24750 beads).

  make_scene.py positions FILE   DPMFoam's constant/kinematicCloudPositions
  make_scene.py data FILE        a LIGGGHTS data file (atom_style granular, types 1 bead,
                                 2 walls), the box the column: 15 x 150 x 450 mm
"""
import math
import sys

D, RHO_P, SPACING = 2.5e-3, 2526.0, 3e-3
COUNTS = (5, 50, 99)
FIRST = (-6e-3, -73.5e-3, 1.5e-3)
BOX = ((-7.5e-3, 7.5e-3), (-75e-3, 75e-3), (0.0, 0.45))


def lattice():
    nx, ny, nz = COUNTS
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                yield tuple(round(FIRST[a] + SPACING * n, 10) for a, n in enumerate((i, j, k)))


def write_positions(path):
    pts = list(lattice())
    with open(path, "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class vectorField; object kinematicCloudPositions; }\n")
        f.write(f"{len(pts)}\n(\n")
        f.writelines(f"({x!r} {y!r} {z!r})\n" for x, y, z in pts)
        f.write(")\n")


def write_data(path):
    pts = list(lattice())
    with open(path, "w") as f:
        f.write("Goldschmidt tutorial lattice (bench/dense_bed/make_scene.py)\n\n")
        f.write(f"{len(pts)} atoms\n2 atom types\n\n")
        for (lo, hi), ax in zip(BOX, "xyz"):
            f.write(f"{lo!r} {hi!r} {ax}lo {ax}hi\n")
        f.write("\nAtoms\n\n")
        for n, (x, y, z) in enumerate(pts, 1):
            f.write(f"{n} 1 {D!r} {RHO_P!r} {x!r} {y!r} {z!r}\n")


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("positions", "data"):
        sys.exit("make_scene.py: usage: make_scene.py positions|data FILE")
    (write_positions if sys.argv[1] == "positions" else write_data)(sys.argv[2])
