#!/usr/bin/python3
"""Coarse-grained stress field of a settled pile (Goldhirsch 2010; Weinhart et al. 2012).

    coarse_grain.py RESULTS_DIR VARIANT [--widths 0.5,1,2] [--samples 3]

The contact stress of a static packing, in the slot's plane (averaged over its thickness),
compression positive:
    sigma_ij(x, z) = sum over contacts of f_i b_j  int_0^1 phi(r - r_2 - s b) ds,
f the force on grain 1 of the contact from grain 2, b = r_1 - r_2 its branch vector, phi a
Gaussian of width w in x and z divided by the slot's thickness (so that it integrates to 1
over the slot), the line integral taken at 5 points along the branch. Contacts with the
glued base grains count, so the field reaches the base. Averaged over the last --samples
contact dumps (the window analyze.py uses).

Per width w (in mean grain diameters): the base stress profile sigma_zz(|x|) at one width
above the base grains' tops and its dip ratio (centre over maximum, the same definition as
analyze.py's strips), and the vertical force balance: at three heights in the pile the
integral of sigma_zz over x times the thickness against the load a field smoothed in z by
the kernel carries there, sum_i W_i [Phi((z_i - z)/w) - Phi((z_base - z)/w)] (W_i a grain's
weight less the fluid's force on it, Phi the normal distribution function).
Writes RESULTS_DIR/VARIANT/coarse_grained.json, coarse_grained_w<w>.vtk (legacy VTK
structured points: sigma_xx, sigma_zz, sigma_xz and the mean stress, for ParaView) and
coarse_grained.png (the sigma_zz field for each width, and the base profiles).
"""
import argparse
import glob
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.environ.get("SOILCFD_TOOLS") or
                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import plotting  # noqa: E402
from analyze import read_contacts, read_grains, step_of  # noqa: E402


def normal_cdf(u):
    return 0.5 * (1 + math.erf(u / math.sqrt(2)))


def gaussian_filter(a, sigma_cells, axis):
    half = int(math.ceil(3 * sigma_cells))
    k = np.exp(-0.5 * (np.arange(-half, half + 1) / sigma_cells) ** 2)
    k /= k.sum()
    return np.apply_along_axis(lambda v: np.convolve(v, k, mode="same"), axis, a)


def field(contacts, sign, w, t_slot, xlim, zlim):
    """sigma_xx, sigma_zz, sigma_xz on a grid of spacing w/4 (x, z centres)."""
    h = w / 4
    xs = np.arange(xlim[0], xlim[1] + h / 2, h)
    zs = np.arange(zlim[0], zlim[1] + h / 2, h)
    grids = {k: np.zeros((len(zs), len(xs))) for k in ("xx", "zz", "xz")}
    c = np.array(contacts)
    p1, p2, f = c[:, [2, 4]], c[:, [5, 7]], sign * c[:, [8, 10]]
    b = p1 - p2
    comp = {"xx": f[:, 0] * b[:, 0], "zz": f[:, 1] * b[:, 1], "xz": 0.5 * (f[:, 0] * b[:, 1] + f[:, 1] * b[:, 0])}
    for s in np.linspace(0.1, 0.9, 5):          # midpoint rule along the branch
        pt = p2 + s * b
        fx = (pt[:, 0] - xs[0]) / h
        fz = (pt[:, 1] - zs[0]) / h
        i0, k0 = np.floor(fx).astype(int), np.floor(fz).astype(int)
        ax, az = fx - i0, fz - k0
        for di, dk, wgt in ((0, 0, (1 - ax) * (1 - az)), (1, 0, ax * (1 - az)), (0, 1, (1 - ax) * az), (1, 1, ax * az)):
            ii, kk = i0 + di, k0 + dk
            ok = (ii >= 0) & (ii < len(xs)) & (kk >= 0) & (kk < len(zs))
            for key, val in comp.items():
                np.add.at(grids[key], (kk[ok], ii[ok]), val[ok] * wgt[ok] / 5)
    for key in grids:   # deposited per node; smoothed into a density per area, then per volume
        g = gaussian_filter(gaussian_filter(grids[key], w / h, 0), w / h, 1)
        grids[key] = g / (h * h * t_slot)
    return xs, zs, grids


def write_vtk(path, xs, zs, grids, t_slot):
    n = len(xs) * len(zs)
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\ncoarse-grained contact stress [Pa], compression positive\nASCII\n")
        f.write("DATASET STRUCTURED_POINTS\nDIMENSIONS %d 1 %d\n" % (len(xs), len(zs)))
        f.write("ORIGIN %r %r %r\nSPACING %r 1 %r\nPOINT_DATA %d\n" % (xs[0], t_slot / 2, zs[0], xs[1] - xs[0], zs[1] - zs[0], n))
        for name, a in (("sigma_xx", grids["xx"]), ("sigma_zz", grids["zz"]), ("sigma_xz", grids["xz"]),
                        ("mean_stress", 0.5 * (grids["xx"] + grids["zz"]))):
            f.write("SCALARS %s float 1\nLOOKUP_TABLE default\n" % name)
            f.write("\n".join("%.6g" % v for v in a.ravel()) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("variant")
    ap.add_argument("--widths", default="0.5,1,2")
    ap.add_argument("--samples", type=int, default=3)
    a = ap.parse_args()
    vdir = os.path.join(a.results, a.variant)
    p = json.load(open(os.path.join(vdir, "parameters.json")))
    if p.get("geometry", "slot") != "slot":
        # the kernel lies in the slot's plane; the 3D pile's stress is read on its base
        print(f"sandpile {a.variant} coarse-grained: not done for the {p['geometry']} geometry (slot piles only)")
        return
    s = json.load(open(os.path.join(vdir, "summary.json")))
    d = 0.5 * (p["d1"] + p["d2"])
    widths = [float(x) for x in a.widths.split(",")]
    contact_files = sorted(glob.glob(os.path.join(vdir, "contacts.*.local")), key=step_of)[-a.samples:]
    grain_files = sorted(glob.glob(os.path.join(vdir, "grains.*.dump")), key=step_of)
    grains = read_grains(grain_files[-1])
    z_base = max(q["z"] + q["radius"] for q in grains if int(q["type"]) == 2)
    pile = [q for q in grains if int(q["type"]) == 1]
    rho_f = p["rho_f"] if p["wet"] else 0.0
    fluid = {}
    if p["wet"]:
        for f in grain_files[-a.samples:]:
            for q in read_grains(f):
                if int(q["type"]) == 1:
                    fluid[int(q["id"])] = fluid.get(int(q["id"]), 0.0) + q["f_cfd[3]"] / a.samples
    windows = [read_contacts(f) for f in contact_files]
    allc = [c for win in windows for c in win]
    # repulsive contacts on average: the force on grain 1 points along b = r1 - r2
    dots = np.array([c[8] * (c[2] - c[5]) + c[9] * (c[3] - c[6]) + c[10] * (c[4] - c[7]) for c in allc])
    sign = 1.0 if dots.sum() >= 0 else -1.0
    X, height = p["X"], s["pile_height"]
    out = {"d_mean": d, "z_base": z_base, "widths": {}}
    plt = plotting.pyplot()
    if plt is not None:
        fig, axes = plt.subplots(len(widths) + 1, 1, figsize=(8, 2.2 * (len(widths) + 1)))
    for n, wd in enumerate(widths):
        w = wd * d
        acc = None
        for win in windows:
            xs, zs, g = field(win, sign, w, p["t_slot"], (-X, X), (0.0, z_base + height + 2 * w))
            acc = g if acc is None else {k: acc[k] + g[k] for k in g}
        grids = {k: v / len(windows) for k, v in acc.items()}
        # base profile one width above the base grains, folded about the axis
        kz = int(np.argmin(abs(zs - (z_base + w))))
        prof = grids["zz"][kz]
        dr = 2 * p["d1"]
        nb = int(X / dr)
        r = [(k + 0.5) * dr for k in range(nb)]
        folded = [float(prof[(abs(xs) >= k * dr) & (abs(xs) < (k + 1) * dr)].mean()) for k in range(nb)]
        smooth = [sum(folded[max(0, k - 1):k + 2]) / len(folded[max(0, k - 1):k + 2]) for k in range(nb)]
        dip = (sum(folded[:2]) / 2) / max(smooth[2:]) if max(smooth[2:]) > 0 else float("nan")
        # vertical force balance at three heights
        balance = []
        for frac in (0.25, 0.5, 0.75):
            z = z_base + frac * height
            k = int(np.argmin(abs(zs - z)))
            carried = float(np.trapz(grids["zz"][k], xs) * p["t_slot"])
            # the load a smoothed field carries through z: each grain's weight (less the
            # fluid's force) counted by the Gaussian's share of its path to the base above z
            above = sum((q["mass"] * p["g"] - fluid.get(int(q["id"]), 0.0)) *
                        (normal_cdf((q["z"] - zs[k]) / w) - normal_cdf((z_base - zs[k]) / w)) for q in pile)
            balance.append({"height_fraction": frac, "z": float(zs[k]), "carried": carried, "weight_above": above,
                            "ratio": carried / above if above > 0 else None})
        out["widths"][str(wd)] = {"w": w, "dip_ratio": dip, "profile_r": r, "profile_sigma_zz": folded,
                                  "force_balance": balance}
        write_vtk(os.path.join(vdir, "coarse_grained_w%s.vtk" % wd), xs, zs, grids, p["t_slot"])
        print("sandpile %s coarse-grained, w = %.2g d: dip ratio %.3f; carried / weight above at 1/4, 1/2, 3/4 of the height: %s"
              % (a.variant, wd, dip, ", ".join("%.3f" % b["ratio"] for b in balance if b["ratio"])))
        if plt is not None:
            ax = axes[n]
            ext = [1e3 * xs[0], 1e3 * xs[-1], 1e3 * zs[0], 1e3 * zs[-1]]
            im = ax.imshow(grids["zz"], origin="lower", extent=ext, aspect="equal", cmap="viridis",
                           vmin=0, vmax=np.percentile(grids["zz"], 99.5))
            ax.set_xlim(-1.1e3 * s["pile_half_width"], 1.1e3 * s["pile_half_width"])
            ax.set_ylim(0, 1e3 * (z_base + 1.2 * height))
            ax.set_title("%s: sigma_zz coarse-grained, w = %.2g d (dip %.2f)" % (a.variant, wd, dip), fontsize=8)
            fig.colorbar(im, ax=ax, label="Pa", shrink=0.8)
            axes[-1].plot([1e3 * x for x in r], folded, label="w = %.2g d" % wd)
    out["strips_dip_ratio"] = s["dip_ratio"]
    json.dump(out, open(os.path.join(vdir, "coarse_grained.json"), "w"), indent=1)
    if plt is not None:
        axes[-1].set_xlabel("r [mm]")
        axes[-1].set_ylabel("sigma_zz at the base [Pa]")
        axes[-1].legend(fontsize=7)
        fig.tight_layout()
        plotting.save(fig, os.path.join(vdir, "coarse_grained.png"), dpi=110)


if __name__ == "__main__":
    main()
