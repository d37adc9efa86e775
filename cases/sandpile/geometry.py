"""The pile's geometry, for the analysis (analyze.py, fabric.py): the quasi-2D slot, folded
about x = 0, or the 3D pile, axisymmetric about the z axis (parameters.json "geometry":
"slot" or "cone"). Each answers the same questions: a point's distance from the axis, the
base area of ring k of width dr, the floor's area, the horizontal frame (outward, across)
at a point, in which the flanks' fabric adds up instead of cancelling, the parts a ring is
cut into for the void ratio's cells, and how a side view sees the pile."""
import math

import numpy as np


class Slot:
    name = "slot"
    view = "slot, seen through its thickness"

    def __init__(self, p):
        self.X, self.t = p["X"], p["t_slot"]

    def radius(self, x, y):
        return abs(x)

    def ring_area(self, k, dr):
        """Both strips k dr <= |x| < (k + 1) dr across the slot's thickness."""
        return 2 * dr * self.t

    def floor_area(self):
        return 2 * self.X * self.t

    def frame(self, x, y):
        """Outward (+-x) and across (y, not flipped: the slot's two flanks are mirror images in x only)."""
        return ((1.0 if x >= 0 else -1.0, 0.0), (0.0, 1.0))

    def ring_parts(self, x):
        """A strip pair's two sides, as masks over the grains' x (each a cell of its own)."""
        return [x < 0, x >= 0]


class Cone:
    name = "cone"
    view = "3D, seen along y"

    def __init__(self, p):
        self.X = p["X"]

    def radius(self, x, y):
        return math.hypot(x, y)

    def ring_area(self, k, dr):
        return math.pi * dr * dr * (2 * k + 1)

    def floor_area(self):
        return 4 * self.X ** 2          # the CFD's square floor under the round base

    def frame(self, x, y):
        r = math.hypot(x, y)
        if r == 0:
            return ((1.0, 0.0), (0.0, 1.0))
        return ((x / r, y / r), (-y / r, x / r))

    def ring_parts(self, x):
        """An annulus is one cell."""
        return [np.ones(len(x), dtype=bool)]


def of(p):
    kinds = {"slot": Slot, "cone": Cone}
    kind = p.get("geometry", "slot")
    if kind not in kinds:
        raise SystemExit(f"ERROR: parameters.json: geometry '{kind}': expected slot or cone")
    return kinds[kind](p)
