"""Homogeneity and fabric of a settled pile, from its last dumps (analyze.py calls it):

- local void ratio: the pile cut into cells of 2 d1 x slot x 2 d1 (x, z) (3D: annuli 2 d1
  wide and 2 d1 high, geometry.py); in each cell that
  lies wholly inside the pile (its top 1.5 d2 below the free surface of its column, its
  bottom above the base grains), e = (1 - phi) / phi with phi the volume of the grains whose
  centres are in it over the cell's; the coefficient of variation of e over the cells. A
  cell with phi below a third of the cells' median is counted as a cavity (a void under an
  arch of the surface that the margin did not hold off): e grows without bound as phi goes
  to 0, so one such cell can carry the CoV, and the count says when it does;
- contact forces between grains: the coefficient of variation of |f| / <f>, and the
  exponential tail P(f / <f>) ~ exp(-beta f / <f>) fitted to the histogram above the mean
  (least squares on the log of the counts);
- fabric tensor F_ij = <n_i n_j> of the unit branch vectors of the grain-grain contacts, and
  its anisotropy: the deviatoric invariant a = sqrt(3/2 F'_ij F'_ij) of its deviator F'
  (0 for an isotropic fabric), the in-plane one 2 |((F_xx - F_zz)/2, F_xz)| / (F_xx + F_zz)
  (the slot's walls thin out the contacts along y), and the angle of its major direction
  from the vertical;
  in the core (r < R/3, R the pile's half-width) and on the flanks (R/3 < r < 2R/3), over
  the pile's lower two thirds, each branch in the frame (outward, across, up) of its
  contact (the slot's left half mirrored onto the right; in 3D the radial frame), so that
  the flanks' tilt F_xz adds up ("x" is then outward, the in-plane measure the r-z
  plane's). The in-plane measure is half Rothenburg and Bathurst's a.
"""
import math

import numpy as np


CAVITY_FRACTION = 1 / 3   # a cell this much emptier than the median one is a cavity


def void_ratio_cov(pile, z_base, surface, dr, geom, d2):
    """CoV of the cells' void ratio, the number of cells, their mean void ratio, and the
    number of cavities among them."""
    x = np.array([q["x"] for q in pile])
    r = np.array([geom.radius(q["x"], q["y"]) for q in pile])
    z = np.array([q["z"] for q in pile]) - z_base
    vol = np.array([4 / 3 * math.pi * q["radius"] ** 3 for q in pile])
    parts = geom.ring_parts(x)
    cells = []
    for k, top in enumerate(surface):
        ring = (r >= k * dr) & (r < (k + 1) * dr)
        for part in parts:
            column = ring & part
            volume = geom.ring_area(k, dr) * dr / len(parts)
            z0 = 0.0
            while z0 + dr <= top - 1.5 * d2:
                phi = vol[column & (z >= z0) & (z < z0 + dr)].sum() / volume
                if phi > 0:
                    cells.append(phi)
                z0 += dr
    if len(cells) < 2:
        return None, len(cells), None, 0
    phi = np.array(cells)
    e = (1 - phi) / phi
    cavities = int((phi < CAVITY_FRACTION * np.median(phi)).sum())
    return float(e.std(ddof=1) / e.mean()), len(cells), float(e.mean()), cavities


def force_tail(mags):
    """CoV of the contact forces and beta of the exponential tail above their mean."""
    f = np.array(mags)
    if len(f) < 20 or f.mean() <= 0:
        return None, None
    x = f / f.mean()
    counts, edges = np.histogram(x[x > 1], bins=np.linspace(1, max(2.0, np.percentile(x, 99.5)), 12))
    centres = 0.5 * (edges[1:] + edges[:-1])
    keep = counts > 0
    beta = -float(np.polyfit(centres[keep], np.log(counts[keep]), 1)[0]) if keep.sum() >= 3 else None
    return float(x.std() / x.mean()), beta


def fabric(contacts, base_ids, geom, x_lo, x_hi, z_base, z_top):
    """Anisotropy and major direction of the fabric of the grain-grain contacts whose midpoint
    has x_lo <= r < x_hi and z_base <= z < z_top."""
    F, n = np.zeros((3, 3)), 0
    for c in contacts:
        if int(c[0]) in base_ids or int(c[1]) in base_ids:
            continue
        xm, ym, zm = 0.5 * (c[2] + c[5]), 0.5 * (c[3] + c[6]), 0.5 * (c[4] + c[7])
        if not (x_lo <= geom.radius(xm, ym) < x_hi and z_base <= zm < z_top):
            continue
        bx, by = c[5] - c[2], c[6] - c[3]
        out, across = geom.frame(xm, ym)      # the flanks' tilts add, not cancel
        b = np.array([bx * out[0] + by * out[1], bx * across[0] + by * across[1], c[7] - c[4]])
        length = np.linalg.norm(b)
        if length == 0:
            continue
        b /= length
        F += np.outer(b, b)
        n += 1
    if n < 10:
        return {"contacts": n}
    F /= n
    dev = F - np.trace(F) / 3 * np.eye(3)
    w, v = np.linalg.eigh(F)
    major = v[:, -1]
    # in the slot's plane (x, z): the walls a few grains apart thin out the y contacts
    plane = 2 * math.hypot(0.5 * (F[0, 0] - F[2, 2]), F[0, 2]) / (F[0, 0] + F[2, 2])
    return {"contacts": n, "anisotropy": float(math.sqrt(1.5 * (dev * dev).sum())), "anisotropy_xz": float(plane),
            "major_from_vertical_deg": float(math.degrees(math.acos(min(1.0, abs(major[2]))))),
            "F_xx": float(F[0, 0]), "F_yy": float(F[1, 1]), "F_zz": float(F[2, 2]), "F_xz": float(F[0, 2])}


def measure(pile, contacts, base_ids, z_base, surface, extent, height, dr, geom, d2, mags):
    cov_e, n_cells, e_mean, cavities = void_ratio_cov(pile, z_base, surface, dr, geom, d2)
    cov_f, beta = force_tail(mags)
    z_top = z_base + 2 / 3 * height
    return {"void_ratio_cov": cov_e, "void_ratio_mean": e_mean, "void_ratio_cells": n_cells,
            "void_ratio_cavity_cells": cavities,
            "contact_force_cov_norm": cov_f, "force_tail_beta": beta,
            "fabric_core": fabric(contacts, base_ids, geom, 0.0, extent / 3, z_base, z_top),
            "fabric_flank": fabric(contacts, base_ids, geom, extent / 3, 2 * extent / 3, z_base, z_top)}
