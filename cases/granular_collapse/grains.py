"""Readers of the granular collapse's LIGGGHTS output: the data file of a prepared column and
the position dumps of a run (id x z radius), and the deposit's height profile."""
import glob
import math
import re

import numpy as np


def section_rows(path, name, columns):
    """The rows of the named section of a LIGGGHTS data file (Atoms, Velocities), each the
    listed columns as floats, in the file's order (the same grain order in every section)."""
    rows, inside = [], False
    for line in open(path):
        s = line.split()
        if not inside:
            inside = line.startswith(name)
            continue
        if s and not s[0].isdigit():
            break
        if len(s) > max(columns):
            rows.append([float(s[k]) for k in columns])
    return np.array(rows)


def read_data(path):
    """Diameters and x, z of the grains in a LIGGGHTS data file (atom_style granular:
    id type diameter density x y z)."""
    a = section_rows(path, "Atoms", (2, 4, 6))
    if not len(a):
        raise SystemExit("%s: no Atoms section with grains" % path)
    return a[:, 0], a[:, 1], a[:, 2]


def read_velocities(path):
    """Translational velocities (vx, vy, vz) of the grains in a LIGGGHTS data file (an
    empty array if it has no Velocities section)."""
    return section_rows(path, "Velocities", (1, 2, 3))


def dumps(folder):
    """(time step, x, z, radius) of every grains_<step>.dump in folder, in time order."""
    files = glob.glob(folder + "/grains_*.dump")
    files.sort(key=lambda f: int(re.search(r"grains_(\d+)\.dump$", f).group(1)))
    for f in files:
        with open(f) as fh:
            lines = fh.read().splitlines()
        step = int(lines[1])
        a = np.loadtxt(lines[9:], ndmin=2)
        yield step, a[:, 1], a[:, 2], a[:, 3]


def top_surface(x, z, r, x0, x1, width):
    """Mean height of the highest grain tops in bins of the given width over [x0, x1)."""
    tops = []
    for a in np.arange(x0, x1 - 0.5 * width, width):
        inside = (x >= a) & (x < a + width)
        if inside.any():
            tops.append((z[inside] + r[inside]).max())
    return float(np.mean(tops)) if tops else 0.0


def height_profile(x, r, T, phi, width, length):
    """Deposit height h(x) [m] in bins of the given width: the grains' volume in the bin over
    phi T width (a layer at volume fraction phi that holds it)."""
    edges = np.arange(0.0, length + 0.5 * width, width)
    vol, _ = np.histogram(x, bins=edges, weights=4.0 / 3.0 * math.pi * r ** 3)
    return 0.5 * (edges[1:] + edges[:-1]), vol / (phi * T * width)


def front(centres, h, threshold):
    """Front of the deposit: where the height profile, smoothed over three bins, first falls
    below threshold going out from the back wall (linear between bin centres), so grains
    scattered ahead of the deposit do not count."""
    hs = np.convolve(h, np.ones(3) / 3, mode="same")
    k = 0
    while k < len(hs) and hs[k] >= threshold:
        k += 1
    if k == 0:
        return 0.0
    if k == len(hs):
        return float(centres[-1])
    return float(centres[k - 1] + (centres[k] - centres[k - 1]) * (hs[k - 1] - threshold) / (hs[k - 1] - hs[k]))


def interior_fraction(x, z, r, T, width, d, min_height):
    """Volume fraction inside a deposit, away from its walls and its surface: grains with
    centres from 2 d above the floor to 2.5 d below the top surface (the highest grain top
    in the bin), 3 d or more off the back wall and off the farthest grain (the gate, at the
    start), in bins of the given width whose top is at least min_height; None if no bin is
    that high."""
    vol, space = 0.0, 0.0
    for a in np.arange(3 * d, x.max() - 3 * d - width + 1e-12, width):
        inside = (x >= a) & (x < a + width)
        if not inside.any():
            continue
        top = (z[inside] + r[inside]).max()
        if top < min_height:
            continue
        lo, hi = 2 * d, top - 2.5 * d
        sel = inside & (z > lo) & (z < hi)
        vol += float((4.0 / 3.0 * math.pi * r[sel] ** 3).sum())
        space += width * T * (hi - lo)
    return vol / space if space > 0 else None
