#!/usr/bin/env python3
"""The prepared column (DEM/in.prep's data file): its volume fraction inside, away from the
walls, the floor, the gate and the surface, its height and the pore-pressure scale
P' = phi (rho_p - rho_f) g H. Writes JSON to stdout."""
import argparse
import json
import math

import numpy as np

from grains import read_data, read_velocities, top_surface

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("data")
for k in ("L0", "T", "d", "rho_p", "rho_f", "g", "wall"):
    ap.add_argument("--" + k, type=float, required=True)
ap.add_argument("--packing", required=True)
ap.add_argument("--N", type=int, required=True)
a = ap.parse_args()

diam, x, z = read_data(a.data)
r = 0.5 * diam
if len(x) != a.N:
    raise SystemExit("%s: %d grains, not the %d asked for: LIGGGHTS could not place them all in the fill "
                     "region of DEM/in.prep (raise its height: the fill's volume fraction)" % (a.data, len(x), a.N))
vol = math.pi / 6 * diam ** 3
H0 = top_surface(x, z, r, 2 * a.d, a.L0 - 2 * a.d, 2 * a.d)
# interior: centres 3 d from the back wall and the gate, between 0.2 and 0.7 of the height
box = (x > 3 * a.d) & (x < a.L0 - 3 * a.d) & (z > 0.2 * H0) & (z < 0.7 * H0)
phi0 = float(vol[box].sum() / ((a.L0 - 6 * a.d) * a.T * 0.5 * H0))
# the same, in four slabs of height: how uniform the column is
slabs = []
for k in range(4):
    lo, hi = (0.1 + 0.2 * k) * H0, (0.3 + 0.2 * k) * H0
    s = (x > 3 * a.d) & (x < a.L0 - 3 * a.d) & (z > lo) & (z < hi)
    slabs.append(float(vol[s].sum() / ((a.L0 - 6 * a.d) * a.T * (hi - lo))))
phi_mean = float(vol.sum() / (a.L0 * a.T * H0))
# at rest when released: the grains' mean kinetic energy over m g' d (g' the buoyant gravity
# the column settled under)
v = read_velocities(a.data)
mass = a.rho_p * vol
g_prep = a.g * (1 - a.rho_f / a.rho_p)
ke = float((0.5 * mass * (v ** 2).sum(axis=1)).mean() / (a.rho_p * math.pi / 6 * a.d ** 3 * g_prep * a.d)) if len(v) == len(x) else None
json.dump({"packing": a.packing, "N": int(len(x)), "phi0": phi0, "phi_slabs": slabs,
           "phi_whole_column": phi_mean, "H0": H0, "L0": a.L0, "aspect_ratio": H0 / a.L0,
           "P_prime": phi0 * (a.rho_p - a.rho_f) * a.g * H0, "x_max": float((x + r).max()),
           "ke_over_mgd_at_release": ke,
           "prep_wall_s": a.wall}, __import__("sys").stdout, indent=1)
