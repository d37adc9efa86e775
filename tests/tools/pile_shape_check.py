#!/usr/bin/python3
"""The sandpile analysis's shape measures (cases/sandpile/analyze.py) on surfaces whose
answers are known exactly:
- a cone of 30 degrees: both repose angles 30 degrees (least squares on points of a line),
  and the height's ring ratio that of the cone's own heights;
- a cone whose top is a crater (the centre 4 of 32 units low, flat to r = 0.5 R): the flank's
  angle is still 30 degrees, the 20-80 % window reads lower (it holds the flat top), and the
  height's ring ratio is 28/32 over the ring of R/8-R/3, which lies on the flat top;
- the void ratio's cells (fabric.py) on a slot filled with a cubic lattice, one grain per
  cell: every cell has the same void ratio (CoV 0) and none is a cavity; with the grain of
  one cell taken out and that of another shrunk to half its diameter, the shrunk cell is the
  one cavity (solid fraction 1/8 of the median's) and the empty cell is no cell at all.
Exits 1 on the first measure off by more than round-off."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "sandpile"))
from analyze import height_ring_ratio, repose_angles  # noqa: E402
from fabric import void_ratio_cov  # noqa: E402
from geometry import Slot  # noqa: E402

ok = True


def need(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond


dr, R, slope = 1.0, 60.0, math.tan(math.radians(30))
r = [(k + 0.5) * dr for k in range(80)]
cone = [max(0.0, slope * (R - x)) for x in r]
window, flank = repose_angles(r, cone, R)
need(abs(window - 30) < 1e-9 and abs(flank - 30) < 1e-9, "cone: repose %.12f, flank %.12f (30)" % (window, flank))
ring = [c for x, c in zip(r, cone) if R / 8 <= x <= R / 3]
want = (cone[0] + cone[1]) / 2 / (sum(ring) / len(ring))
got = height_ring_ratio(r, cone, R)
need(abs(got - want) < 1e-12 and got > 1, "cone: height ring ratio %.12f (%.12f, above 1: the centre is highest)" % (got, want))

top = slope * R / 2
crater = [(top - 4 * top / 32 if x < 4 else top) if x < R / 2 else c for x, c in zip(r, cone)]
window, flank = repose_angles(r, crater, R)
need(abs(flank - 30) < 1e-9, "crater: flank repose %.12f (30)" % flank)
need(window < 25, "crater: the 20-80 %% window reads %.2f, below the flank's (it holds the flat top)" % window)
got = height_ring_ratio(r, crater, R)
need(abs(got - 28 / 32) < 1e-12, "crater: height ring ratio %.12f (28/32 = 0.875)" % got)

# A slot 1 wide (t), 20 cells of 2 either side, 10 high: a grain at each cell's centre
slot = Slot({"X": 40.0, "t_slot": 1.0})
cell, radius = 2.0, 0.5
lattice = [{"x": sx * (k + 0.5) * cell, "y": 0.0, "z": (j + 0.5) * cell, "radius": radius}
           for sx in (-1, 1) for k in range(20) for j in range(10)]
surface = [10 * cell + 1.5 * 1.0] * 20     # every column's cells inside the pile (d2 = 1)
cov, n, mean, cavities = void_ratio_cov(lattice, 0.0, surface, cell, slot, 1.0)
need(n == 400 and cov < 1e-12 and cavities == 0, "lattice: %d cells, void ratio CoV %.2e, %d cavities (400, 0, 0)" % (n, cov, cavities))
holed = [q for q in lattice if not (q["x"] == 5.0 and q["z"] == 5.0)]
for q in holed:
    if q["x"] == 9.0 and q["z"] == 9.0:
        q["radius"] = radius / 2
cov, n, mean, cavities = void_ratio_cov(holed, 0.0, surface, cell, slot, 1.0)
phi = 4 / 3 * math.pi * radius ** 3 / (cell * 1.0 * cell)   # a grain in a cell of 2 x 1 x 2
e_full, e_half = (1 - phi) / phi, (1 - phi / 8) / (phi / 8)
mean_e = (398 * e_full + e_half) / 399
want = math.sqrt((398 * (e_full - mean_e) ** 2 + (e_half - mean_e) ** 2) / 398) / mean_e
need(n == 399 and cavities == 1 and abs(cov - want) < 1e-12,
     "one cell empty, one with a grain of half the size: %d cells, %d cavity, CoV %.12f (399, 1, %.12f)" % (n, cavities, cov, want))

sys.exit(0 if ok else 1)
